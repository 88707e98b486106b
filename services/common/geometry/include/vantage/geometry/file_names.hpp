#pragma once

#include <string>

namespace vantage {

// The file name's extension with its dot, in lower case ("scan.PLY" → ".ply"; "" when there is none), so formats are
// recognised whatever case the file was saved with.
std::string LowerCaseExtension(const std::string& path);

}  // namespace vantage
