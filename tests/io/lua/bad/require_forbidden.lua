-- require_forbidden.lua: a module name that is a path out of the folder
local m = require('../every_call')
