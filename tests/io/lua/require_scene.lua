-- require_scene.lua: the scene is built by a helper module (shapes_helper.lua
-- beside it), required twice; tests/io/lua_require_test.cpp checks the result.
local shapes = require('shapes_helper')
assert(require('shapes_helper') == shapes, 'a second require returns the cached module')
assert(shapes_helper_loads == 1, 'the module ran once')
assert(shapes.name == 'shapes_helper', 'the module gets its name as ...')

root = gr.node('root')
root:add_child(shapes.ring('ring', 4, 3))
lamp = gr.light({0, 5, 10}, {1, 1, 1}, {1, 0, 0})
gr.render(root, 'require_scene.png', 32, 32, {0, 0, 12}, {0, 0, -1}, {0, 1, 0}, 50,
          {0.2, 0.2, 0.2}, {lamp})
