"""Reads the 8-bit RGB and RGBA PNG files the sculptor writes, without third-party modules."""
import struct
import zlib


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


class PngImage:
    def __init__(self, path):
        with open(path, "rb") as file:
            data = file.read()
        if data[:8] != b"\x89PNG\r\n\x1a\n":
            raise ValueError(f"{path}: not a PNG file")
        position, compressed = 8, b""
        while position < len(data):
            length, kind = struct.unpack(">I4s", data[position:position + 8])
            body = data[position + 8:position + 8 + length]
            if kind == b"IHDR":
                self.width, self.height, depth, colour = struct.unpack(">IIBB", body[:10])
                if depth != 8 or colour not in (2, 6):
                    raise ValueError(f"{path}: only 8-bit RGB or RGBA is read here")
                self.channels = 3 if colour == 2 else 4
            elif kind == b"IDAT":
                compressed += body
            position += 12 + length
        self._rows = self._unfilter(zlib.decompress(compressed))

    def _unfilter(self, raw):
        stride, n = self.width * self.channels, self.channels
        rows, previous, offset = [], bytearray(stride), 0
        for _ in range(self.height):
            kind, row = raw[offset], bytearray(raw[offset + 1:offset + 1 + stride])
            offset += 1 + stride
            for i in range(stride):
                left = row[i - n] if i >= n else 0
                up, up_left = previous[i], (previous[i - n] if i >= n else 0)
                if kind == 1:
                    row[i] = (row[i] + left) & 0xFF
                elif kind == 2:
                    row[i] = (row[i] + up) & 0xFF
                elif kind == 3:
                    row[i] = (row[i] + (left + up) // 2) & 0xFF
                elif kind == 4:
                    row[i] = (row[i] + _paeth(left, up, up_left)) & 0xFF
            rows.append(row)
            previous = row
        return rows

    def pixel(self, x, y):
        """(r, g, b) at column x, row y (the top row is 0)."""
        start = x * self.channels
        return tuple(self._rows[y][start:start + 3])
