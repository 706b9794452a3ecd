-- syntax_module.lua: a module that does not parse
local M = {
return M
