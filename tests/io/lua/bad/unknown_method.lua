-- unknown_method.lua: nodes cannot shear
root = gr.node('root')
root:shear(1, 0, 0)
