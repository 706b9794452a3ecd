-- cows.lua: a herd of instanced cows, a buckyball on a pedestal and two
-- spheres on a floor, in the manner of the CS488 A4 sample scenes (written
-- for vkray). The meshes are the course's, read in place from
-- ../shared/scenes/external/cs488-meshes/ (paths relative to this script).
--   vkray render scenes/lua/cows.lua                 -> cows.png
--   vkray render scenes/lua/cows.lua --integrator bounds   (bounding volumes)
meshes = '../../../shared/scenes/external/cs488-meshes/'

hide = gr.material({0.84, 0.6, 0.53}, {0.3, 0.3, 0.3}, 20)
grass = gr.material({0.1, 0.7, 0.1}, {0.0, 0.0, 0.0}, 0)
stone = gr.material({0.8, 0.7, 0.7}, {0.0, 0.0, 0.0}, 0)
gold = gr.material({0.9, 0.8, 0.4}, {0.8, 0.8, 0.4}, 25)
blue = gr.material({0.2, 0.3, 0.9}, {0.6, 0.6, 0.6}, 60)

scene = gr.node('scene')

-- the floor: the course's unit plane, stretched
floor = gr.mesh('floor', meshes .. 'plane.obj')
floor:set_material(grass)
floor:scale(40, 1, 40)
scene:add_child(floor)

-- one cow, standing on y = 0 (the mesh spans y in [-3.64, 2.76])
cow_mesh = gr.mesh('cow_mesh', meshes .. 'cow.obj')
cow_mesh:set_material(hide)
cow = gr.node('cow')
cow:translate(0, 3.64, 0)
cow:add_child(cow_mesh)

-- three instances of it, each placed by its own node
herd = {{-14, -4, 30}, {-3, -18, -10}, {13, -2, 160}}
for i, place in ipairs(herd) do
  stand = gr.node('cow_' .. i)
  stand:scale(0.9, 0.9, 0.9)
  stand:rotate('Y', place[3])
  stand:translate(place[1], 0, place[2])
  stand:add_child(cow)
  scene:add_child(stand)
end

-- a pedestal with a buckyball on it
pedestal = gr.nh_box('pedestal', {3, 0, 4}, 3)
pedestal:set_material(stone)
scene:add_child(pedestal)
ball = gr.mesh('buckyball', meshes .. 'buckyball.obj')
ball:set_material(gold)
ball:rotate('x', 20)
ball:translate(4.5, 3 + 2.43, 5.5)
scene:add_child(ball)

-- spheres: one placed by transforms, one given by centre and radius
egg = gr.sphere('egg')
egg:set_material(blue)
egg:scale(1.5, 2, 1.5)
egg:translate(10, 2, 9)
scene:add_child(egg)
marble = gr.nh_sphere('marble', {-6, 1.2, 9}, 1.2)
marble:set_material(blue)
scene:add_child(marble)

sun = gr.light({-20, 40, 30}, {0.8, 0.8, 0.8}, {1, 0, 0})
lamp = gr.light({15, 10, 20}, {0.4, 0.4, 0.5}, {1, 0, 0})
gr.render(scene, 'cows.png', 256, 192,
          {0, 9, 32}, {0, -0.28, -1}, {0, 1, 0}, 50,
          {0.3, 0.3, 0.3}, {sun, lamp})
