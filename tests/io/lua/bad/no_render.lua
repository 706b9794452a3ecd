-- no_render.lua: builds a scene but never renders it
root = gr.node('root')
