-- wrong_type.lua: a string where the radius goes
root = gr.node('root')
s = gr.nh_sphere('s', {0, 0, 0}, 'big')
