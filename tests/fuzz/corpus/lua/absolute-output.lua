root = gr.node('root')
gr.render(root, '/tmp/x.png', 8, 8, {0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 40, {0.1, 0.1, 0.1}, {})
