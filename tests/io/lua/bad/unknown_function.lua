-- unknown_function.lua: gr has no torus
root = gr.node('root')
t = gr.torus('t', 2, 0.5)
