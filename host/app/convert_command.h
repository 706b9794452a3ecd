// convert_command.h — `vkray convert IN -o OUT.json`: any scene vkray loads,
// written in the native JSON format with its meshes as PLY files beside it
// (io/json_writer.h).
#pragma once

#include <string>

namespace vkray::app {

/// Loads `input`, writes `output` with the scene's camera `camera` (by
/// index or name, as `render --camera`; empty: the default one); prints the
/// files written (and what the format could not say) on stderr. Returns the
/// exit status; throws InputError for bad input, RuntimeError when a file
/// cannot be written.
int run_convert(const std::string& input, const std::string& output,
                const std::string& camera = "");

} // namespace vkray::app
