-- index_out_of_range.lua: a mesh whose face index is out of range
root = gr.node('root')
m = gr.mesh('m', 'bad_index.obj')
