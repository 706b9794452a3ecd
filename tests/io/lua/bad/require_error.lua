-- require_error.lua: the module it requires fails at its own line
root = gr.node('root')
local m = require('error_module')
