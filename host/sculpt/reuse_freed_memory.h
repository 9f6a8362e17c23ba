// Memory that a step frees is handed to the next step's arrays instead of back to the system.
// Touching fresh pages is what a step on a large mesh costs most on a virtual machine (24 MB
// of them took 130-180 ms on the 2-core test machine, against under 1 ms when reused), and each
// deformation, commit, undo and redo frees and allocates arrays of that size.
#pragma once

namespace ballmouse::sculpt {

/// For the whole process, once at its start: blocks up to 32 MB come from the heap and freed
/// ones stay there for reuse, up to 1 GiB of them.
void reuse_freed_memory();

}  // namespace ballmouse::sculpt
