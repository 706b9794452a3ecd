-- bad_axis.lua: there is no w axis
root = gr.node('root')
root:rotate('w', 30)
