#!/usr/bin/env bash
# Regenerates the fuzz seed corpora in tests/corpus/ (scripts/fuzz.sh and the "fuzz" tests read
# them): make-corpus.sh [PART...], every part by default. SCULPT=PROGRAM uses that
# ballmouse-sculpt instead of building the default preset's.
#  serial    tests/corpus/serial/: every emulated model, found and initialised by the virtual
#            host, playing the built-in tour, plus the scripted session tests/corpus/session.jsonl
#  our_meshes  tests/corpus/read_{obj,off,ply,stl}/ours-*: small meshes written by
#            ballmouse-sculpt's own writers, text and binary, PLY also big-endian (the
#            little-endian file with every value byte-swapped)
#  blender_meshes  tests/corpus/read_{obj,ply,stl}/blender-*: the same written by Blender, headless
#  sessions  tests/corpus/session_log/: the sculptor's logs from tests/sculpt/data, and their
#            edits on a primitive
#  scripts   tests/corpus/emulator_script/: the emulator's scripted session and a few short ones
#  usbip     tests/corpus/usbip_server/: URB streams as vhci-hcd sends them after the import
#  mappings  tests/corpus/mapping_file/: input mapping files, full, partial and commented
set -euo pipefail
cd "$(dirname "$0")/.."
corpus=tests/corpus
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(serial our_meshes blender_meshes sessions scripts usbip mappings)

serial() {
  cmake --build --preset default --target ballmouse
  mkdir -p $corpus/serial
  for model in 4000flx 3003 2003 magellan magellan-turbo spaceball5000 spaceorb; do
    build/ballmouse emulate --model "$model" --offline --out "$corpus/serial/$model-tour.bin" \
      --duration 20
    build/ballmouse emulate --model "$model" --script $corpus/session.jsonl \
      --offline --out "$corpus/serial/$model-session.bin"
  done
}

# ballmouse-sculpt replays a log that makes a primitive, then saves it in every format.
save_primitive() {
  local shape=$1 arguments=$2 work
  work=$(mktemp -d)
  echo "{\"ev\":\"cmd\",\"name\":\"primitive\",\"shape\":\"$shape\"$arguments}" >"$work/make.jsonl"
  for format in obj off ply stl; do
    "$sculpt" --headless --replay "$work/make.jsonl" \
      --save "$corpus/read_$format/ours-$shape.$format"
    [ $format = obj ] || "$sculpt" --headless --replay "$work/make.jsonl" \
      --ascii --save "$corpus/read_$format/ours-$shape-ascii.$format"
  done
  rm -r "$work"
}

# A little-endian binary PLY with every property value byte-swapped: the same mesh, big-endian.
big_endian_ply() {
  python3 - "$1" "$2" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode("ascii")
sizes = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I",
         "float": "f", "double": "d", "int8": "b", "uint8": "B", "int16": "h", "uint16": "H",
         "int32": "i", "uint32": "I", "float32": "f", "float64": "d"}
elements = []
for line in header.splitlines():
    words = line.split()
    if words[:1] == ["element"]:
        elements.append((int(words[2]), []))
    elif words[:1] == ["property"]:
        elements[-1][1].append(words[1:])
body, at, out = data[end:], 0, bytearray()
def move(code):
    global at
    (value,) = struct.unpack_from("<" + code, body, at)
    at += struct.calcsize(code)
    out.extend(struct.pack(">" + code, value))
    return value
for count, properties in elements:
    for _ in range(count):
        for words in properties:
            if words[0] == "list":
                for _ in range(move(sizes[words[1]])):
                    move(sizes[words[2]])
            else:
                move(sizes[words[0]])
open(sys.argv[2], "wb").write(header.replace("binary_little_endian", "binary_big_endian")
                               .encode("ascii") + out)
PY
}

our_meshes() {
  sculpt=${SCULPT:-}
  if [ -z "$sculpt" ]; then
    cmake --build --preset default --target ballmouse-sculpt
    sculpt=build/ballmouse-sculpt
  fi
  mkdir -p $corpus/read_obj $corpus/read_off $corpus/read_ply $corpus/read_stl
  save_primitive cube ''
  save_primitive icosphere ',"level":0'
  save_primitive cylinder ',"segments":6,"rings":1'
  save_primitive grid ',"segments":3'
  big_endian_ply $corpus/read_ply/ours-icosphere.ply $corpus/read_ply/ours-icosphere-big-endian.ply
}

# Blender 3.4's exporters; it has none for OFF.
blender_meshes() {
  local out
  mkdir -p $corpus/read_obj $corpus/read_ply $corpus/read_stl
  out=$(realpath $corpus)
  blender -b --factory-startup --python-expr "
import bpy
shapes = {
    'cube': lambda: bpy.ops.mesh.primitive_cube_add(),
    'ico': lambda: bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=1),
    'cone': lambda: bpy.ops.mesh.primitive_cone_add(vertices=7),
}
for name, make in shapes.items():
    bpy.ops.object.select_all(action='SELECT')
    bpy.ops.object.delete()
    make()
    base = '$out/read_%s/blender-' + name
    bpy.ops.wm.obj_export(filepath=base % 'obj' + '.obj', export_selected_objects=True,
                          export_materials=False, export_uv=False)
    bpy.ops.export_mesh.ply(filepath=base % 'ply' + '.ply', use_ascii=False, use_uv_coords=False,
                            use_colors=False)
    bpy.ops.export_mesh.ply(filepath=base % 'ply' + '-ascii.ply', use_ascii=True,
                            use_uv_coords=False, use_colors=False)
    bpy.ops.export_mesh.stl(filepath=base % 'stl' + '.stl', ascii=False, use_selection=True)
    bpy.ops.export_mesh.stl(filepath=base % 'stl' + '-ascii.stl', ascii=True, use_selection=True)
" >/dev/null
  big_endian_ply $corpus/read_ply/blender-cone.ply $corpus/read_ply/blender-cone-big-endian.ply
}

sessions() {
  mkdir -p $corpus/session_log
  cp tests/sculpt/data/*.jsonl $corpus/session_log/
  # The same edits on a primitive: the fuzz target blanks the lines that load or save.
  sed 's/"name":"load","path":"octahedron.obj"/"name":"primitive","shape":"icosphere","level":0/' \
    tests/sculpt/data/load_and_edit.jsonl >$corpus/session_log/edit-icosphere.jsonl
}

scripts() {
  mkdir -p $corpus/emulator_script
  # The first byte picks the family (0 Spaceball, 1 Magellan, 2 SpaceOrb); the script follows.
  for family in 0 1 2; do
    { printf "\\x0$family"; cat $corpus/session.jsonl; } >$corpus/emulator_script/session-$family.bin
  done
  printf '\x01{"t":0.5,"axes":[1,2,3,4,5,6]}\n\n{"t":0.25,"event":"power-off"}\n{"t":1,"event":"power-on"}\n' \
    >$corpus/emulator_script/axes-and-power.bin
  printf '\x00{"t":0,"raw":[32767,-32768,0,0,0,0],"buttons":65535}\n{"t":2.5e-6,"buttons":0}\n' \
    >$corpus/emulator_script/extremes.bin
}

usbip() {
  mkdir -p $corpus/usbip_server
  python3 - $corpus/usbip_server <<'PY'
import struct, sys
folder = sys.argv[1]
IN, OUT = 1, 0
def submit(seq, direction, endpoint, length, setup=b"\0" * 8, data=b""):
    header = struct.pack(">10I", 1, seq, 0x10002, direction, endpoint, 0, length, 0,
                         0xFFFFFFFF, 0)
    return header + setup + data
def unlink(seq, victim):
    return struct.pack(">6I", 2, seq, 0x10002, 0, 0, victim) + b"\0" * 24
def setup(request_type, request, value, index, length):
    return struct.pack("<BBHHH", request_type, request, value, index, length)
get_device = setup(0x80, 6, 0x0100, 0, 18)
get_configuration = setup(0x80, 6, 0x0200, 0, 255)
get_report_descriptor = setup(0x81, 6, 0x2200, 0, 512)
set_configuration = setup(0x00, 9, 1, 0, 0)
get_settings = setup(0xA1, 1, 0x0342, 0, 64)
set_led = setup(0x21, 9, 0x0204, 0, 2)
streams = {
    "enumerate.bin": submit(1, IN, 0, 18, get_device) + submit(2, IN, 0, 255, get_configuration)
    + submit(3, OUT, 0, 0, set_configuration) + submit(4, IN, 0, 512, get_report_descriptor),
    "short-buffers.bin": submit(1, IN, 0, 8, get_device) + submit(2, IN, 0, 4, get_configuration)
    + submit(3, IN, 0, 0, get_report_descriptor),
    "interrupt.bin": submit(1, OUT, 0, 0, set_configuration) + submit(2, IN, 1, 64)
    + submit(3, IN, 1, 3) + unlink(4, 3) + submit(5, IN, 1, 64),
    "feature-and-led.bin": submit(1, OUT, 0, 0, set_configuration)
    + submit(2, IN, 0, 64, get_settings) + submit(3, OUT, 0, 2, set_led, b"\x04\x01")
    + submit(4, OUT, 2, 2, data=b"\x04\x00"),
}
for name, stream in streams.items():
    open(f"{folder}/{name}", "wb").write(stream)
PY
}

mappings() {
  mkdir -p $corpus/mapping_file
  cat >$corpus/mapping_file/full.json <<'JSON'
{
  "axes": {
    "tx": {"source": "tx", "invert": false, "sensitivity": 1.0},
    "ty": {"source": "tz", "invert": true},
    "tz": {"source": "ty", "invert": true},
    "rx": {"source": "rx", "sensitivity": 0.5},
    "ry": {"source": "rz", "invert": true},
    "rz": {"source": "ry", "invert": true, "sensitivity": 2}
  },
  "sensitivity": 1.5,
  "dead_zone": 12,
  "lock": "rotation",
  "dominant_axis": true,
  "smoothing": 0.25
}
JSON
  cat >$corpus/mapping_file/commented.json <<'JSON'
// Slower translation, no rotation.
{
  "lock": "translation", /* the cap only turns */
  "dead_zone": 0,
  "axes": {"tz": {"sensitivity": 0.1}}
}
JSON
  printf '{}\n' >$corpus/mapping_file/empty-object.json
  printf '{"lock": "sideways", "smoothing": 1}\n' >$corpus/mapping_file/bad-values.json
}

for part in "${parts[@]}"; do
  "$part"
done
