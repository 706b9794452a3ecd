-- cycle_module.lua: a module that requires itself while it loads
local again = require('cycle_module')
