// The compile room sees its own headers and those of the rooms it links.
#include "interpreter/check/checked_system.hpp"
#include "interpreter/compile/model.hpp"

int main() { return 0; }
