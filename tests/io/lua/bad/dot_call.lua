-- dot_call.lua: a method called with a dot instead of a colon
root = gr.node('root')
root.translate(1, 2, 3)
