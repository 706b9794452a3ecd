local n = gr.sphere('s')
for i = 1, 60 do local p = gr.node('n' .. i); p:add_child(n); p:add_child(n); n = p end
root = gr.node('root'); root:add_child(n)
gr.render(root, 'out.png', 8, 8, {0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 40, {0.1, 0.1, 0.1}, {})
