#pragma once
//! Where srpgnc's shipped files are (scenarios/, data/, tools/): $SRPGNC_DATA_DIR when set; else
//! <prefix>/share/srpgnc next to the executable (an install or an unpacked .deb); else, for an
//! executable still in its build tree, the source tree it was built from.
#include <string>

namespace srpgnc::app {

//! The folder, or an InputError saying how to point at one.
[[nodiscard]] std::string dataDir();

}  // namespace srpgnc::app
