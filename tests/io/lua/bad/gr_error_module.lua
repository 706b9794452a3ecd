-- gr_error_module.lua: a module whose gr call is wrong
local s = gr.nh_sphere('s', {0, 0, 0}, 'big')
