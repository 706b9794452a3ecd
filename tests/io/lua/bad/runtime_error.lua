-- runtime_error.lua: arithmetic on an undefined global
root = gr.node('root')
size = radius * 2
