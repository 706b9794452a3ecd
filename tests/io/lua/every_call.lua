-- every_call.lua: every gr function and node method, for
-- tests/io/lua_scene_test.cpp, which asserts on the numbers written here.
-- The mesh is the project's icosahedron (scripts/make_meshes.py).
ico_file = '../../../scenes/meshes/icosahedron.obj'

red = gr.material({0.8, 0.1, 0.1}, {0.5, 0.5, 0.5}, 25)
blue = gr.material({0.1, 0.1, 0.8}, {0, 0, 0}, 0)

root = gr.node('root')

-- in the order written: scale, then rotate, then translate
s = gr.sphere('s')
s:scale(2, 2, 2)
s:rotate('Z', 90)
s:translate(10, 0, 0)
s:set_material(red)
root:add_child(s)

b = gr.nh_box('b', {1, 2, 3}, 4)
b:set_material(blue)
root:add_child(b)

ns = gr.nh_sphere('ns', {0, 5, 0}, 1.5)
ns:set_material(red)
root:add_child(ns)

c = gr.cube('c') -- no material: the default
c:translate(0, -1, 0)
root:add_child(c)

-- instancing: one arm under two parents, one of them a joint
ico = gr.mesh('ico', ico_file)
ico:set_material(blue)
arm = gr.node('arm')
arm:add_child(ico)
left = gr.node('left')
left:translate(-5, 0, 0)
left:add_child(arm)
right = gr.joint('right', {-90, 30, 90}, {-45, 0, 45})
right:translate(5, 0, 0)
right:add_child(arm)
root:add_child(left)
root:add_child(right)

-- the same file again is the same mesh
ico2 = gr.mesh('ico2', ico_file)
ico2:set_material(red)
ico2:rotate('y', 90)
root:add_child(ico2)

l1 = gr.light({0, 10, 10}, {0.9, 0.9, 0.9}, {1, 0, 0})
l2 = gr.light({-10, 10, 0}, {0.5, 0.4, 0.3}, {1, 0.1, 0.01})
gr.render(root, 'every_call.png', 64, 48,
          {0, 2, 30}, {0, 0, -2}, {0, 1, 0.5}, 50,
          {0.3, 0.3, 0.3}, {l1, l2})
