-- require_missing.lua: no such module beside the script
root = gr.node('root')
local m = require('no_such_module')
