local root = gr.node("r")
local n = root
for i = 1, 1e6 do local m = gr.node("n"); n:add_child(m); n = m end
