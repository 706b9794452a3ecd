-- error_call.lua: the script raises its own error inside a function
local function check(x)
  if x > 1 then
    error('x is too big', 0)
  end
end
check(2)
