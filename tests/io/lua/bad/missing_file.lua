-- missing_file.lua: a mesh file that is not there
root = gr.node('root')

m = gr.mesh('m', 'no_such_mesh.obj')
