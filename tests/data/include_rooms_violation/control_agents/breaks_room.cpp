// A file that breaks its room on purpose: include_rooms_violation_test expects the check to
// fail on this tree.
#include "planner/instance.hpp"
