#include "explore/version.h"

namespace explore {

const char* library_version() { return EXPLORE_VERSION_STRING; }

}  // namespace explore
