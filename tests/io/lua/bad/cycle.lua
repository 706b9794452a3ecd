-- cycle.lua: a node under its own child
a = gr.node('a')
b = gr.node('b')
a:add_child(b)
b:add_child(a)
