-- short_vector.lua: a light position with two coordinates
l = gr.light({0, 10}, {1, 1, 1}, {1, 0, 0})
