-- truncated.lua: the file ends inside a call
root = gr.node('root')
gr.render(root, 'truncated.png', 64, 64,
