-- analytic.lua: a sphere lit by a light at the eye, for a closed-form
-- check of the centre pixel (tests/io/lua_render_test.cpp):
--   ambient x kd + (kd + ks) / (c0 + c1 d + c2 d^2), d = 4
m = gr.material({0.5, 0.4, 0.3}, {0.2, 0.2, 0.2}, 10)
root = gr.node('root')
ball = gr.nh_sphere('ball', {0, 0, 0}, 1)
ball:set_material(m)
root:add_child(ball)
eye_light = gr.light({0, 0, 5}, {1, 1, 1}, {0.5, 0.1, 0.01})
gr.render(root, 'analytic.png', 5, 5, {0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 20,
          {0.1, 0.1, 0.1}, {eye_light})
