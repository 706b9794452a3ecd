-- no_value_helper.lua: a module that returns nothing (require gives true).
no_value_loads = (no_value_loads or 0) + 1
