-- bad_light_list.lua: the second entry of the light list is not a light
root = gr.node('root')
l = gr.light({0, 10, 0}, {1, 1, 1}, {1, 0, 0})
gr.render(root, 'bad_light_list.png', 8, 8, {0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 50,
          {0.1, 0.1, 0.1}, {l, 42})
