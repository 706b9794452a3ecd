-- material_on_node.lua: a transform node takes no material
m = gr.material({1, 1, 1}, {0, 0, 0}, 0)
root = gr.node('root')
root:set_material(m)
