// The compile room must not see the session, which depends on it: this
// include has to fail to compile.
#include "interpreter/compile/model.hpp"
#include "interpreter/session/session.hpp"

int main() { return 0; }
