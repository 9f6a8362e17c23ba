// Leaves the firmware for the board's bootloader (firmware/board.h's kBootloader), so that the
// host can write new firmware without the reset button. The caller detaches from USB first and
// gives the host time to see it.
#pragma once

namespace ballmouse {

[[noreturn]] void bootloader_enter();

}  // namespace ballmouse
