// Registers every native block of this library with the interpreter, which
// then finds them by name in `syst` without including their headers.
#pragma once

namespace clyde::blocks {

void register_all();

}  // namespace clyde::blocks
