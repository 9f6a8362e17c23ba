"""A test-only AVR109 ("butterfly") bootloader on a pty, speaking the commands avrdude's avr109
programmer sends, as Atmel's application note AVR109 describes them, with the ATmega32U4's
32 KiB flash in memory and Caterina's answers (software id, 128-byte blocks, device code 0x44,
the application section below 0x7000). It can drop the line after a number of blocks, as a
cable pulled mid-write does, or store one byte wrong, as a failing flash cell does."""
import os
import threading
import tty

FLASH_SIZE = 32 * 1024
BOOTLOADER_START = 0x7000
BLOCK_SIZE = 128
DEVICE_CODE = 0x44
SIGNATURE = bytes([0x1E, 0x95, 0x87])  # the ATmega32U4's, sent lowest byte last
CR = b"\r"


class Avr109Responder:
    def __init__(self, flash=None, cut_after_blocks=None, corrupt_address=None):
        self.flash = bytearray(flash) if flash is not None else bytearray(b"\xff" * FLASH_SIZE)
        self.cut_after_blocks = cut_after_blocks
        self.corrupt_address = corrupt_address
        self.commands = []  # the command letters, in order
        self.blocks_written = 0
        self.cut = False
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        self.port = os.ttyname(self._slave)
        self._address = 0  # in words for flash, as the protocol counts
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._thread.start()

    def close(self):
        if not self.cut:
            os.close(self._master)
        os.close(self._slave)
        self._thread.join(timeout=5)

    def _take(self, count):
        data = b""
        while len(data) < count:
            chunk = os.read(self._master, count - len(data))
            if not chunk:
                raise OSError("end of file")
            data += chunk
        return data

    def _serve(self):
        try:
            while True:
                command = self._take(1)
                answer = self._answer(command)
                if self.cut:
                    return
                if answer:
                    os.write(self._master, answer)
        except OSError:
            return  # the port closed: the run is over

    def _answer(self, command):
        letter = command.decode("latin-1")
        if command == b"\x1b":
            return b""  # sync: no answer
        self.commands.append(letter)
        fixed = {
            "S": b"CATERIN", "V": b"10", "v": b"?", "p": b"S", "a": b"Y",
            "b": b"Y" + BLOCK_SIZE.to_bytes(2, "big"), "t": bytes([DEVICE_CODE, 0]),
            "P": CR, "L": CR, "E": CR, "s": SIGNATURE[::-1],
            "F": b"\xff", "N": b"\xd8", "Q": b"\xcb", "r": b"\xec",
        }
        if letter in fixed:
            return fixed[letter]
        if letter == "T":
            self._take(1)
            return CR
        if letter == "e":
            self.flash[:BOOTLOADER_START] = b"\xff" * BOOTLOADER_START
            return CR
        if letter == "A":
            self._address = int.from_bytes(self._take(2), "big")
            return CR
        if letter == "H":
            self._address = int.from_bytes(self._take(3), "big")
            return CR
        if letter == "B":
            return self._block_load()
        if letter == "g":
            length = int.from_bytes(self._take(2), "big")
            memory = self._take(1)
            if memory != b"F":
                return b"\xff" * length
            start = 2 * self._address
            self._address += length // 2
            return bytes(self.flash[start:start + length])
        return b"?"

    def _block_load(self):
        length = int.from_bytes(self._take(2), "big")
        memory = self._take(1)
        data = bytearray(self._take(length))
        if memory != b"F":
            return CR  # EEPROM: taken, not kept
        start = 2 * self._address
        if start + length > BOOTLOADER_START:
            return b"?"  # Caterina will not overwrite itself
        if self.corrupt_address is not None and start <= self.corrupt_address < start + length:
            data[self.corrupt_address - start] ^= 0x01
        self.flash[start:start + length] = data
        self._address += length // 2
        self.blocks_written += 1
        if self.cut_after_blocks is not None and self.blocks_written >= self.cut_after_blocks:
            self.cut = True
            os.close(self._master)
        return CR
