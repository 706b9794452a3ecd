-- endless_module.lua: a module that never returns (the step budget ends it)
while true do end
