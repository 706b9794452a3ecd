-- shapes_helper.lua: a module for require_scene.lua. Its value is a table of
-- node builders; it counts its loads in a global.
shapes_helper_loads = (shapes_helper_loads or 0) + 1
local M = {name = ...}
M.red = gr.material({0.8, 0.1, 0.1}, {0.5, 0.5, 0.5}, 25)

-- `count` unit spheres on a circle of `radius` about +z, the first on +x
function M.ring(name, count, radius)
  local ring = gr.node(name)
  for i = 0, count - 1 do
    local angle = 2 * math.pi * i / count
    local s = gr.sphere(name .. i)
    s:translate(radius * math.cos(angle), radius * math.sin(angle), 0)
    s:set_material(M.red)
    ring:add_child(s)
  end
  return ring
end

return M
