-- error_module.lua: a module with a runtime error (for require_error.lua)
local M = {}
M.size = 2
M.depth = undefined_table.depth
return M
