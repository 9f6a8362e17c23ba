# Blender's half of scripts/bench-vs-blender.sh, the same steps as ballmouse_steps with the same
# output: "STEP MIN MEDIAN MAX COUNT CPU" (wall-clock milliseconds, vertices moved or triangles
# read or written, the median of the process's CPU milliseconds), timed around the operator only.
#
#   blender -b --factory-startup --python-exit-code 1 --python blender_steps.py -- STEP ...
#     deform REACH REPEAT  655,362-vertex icosphere (subdivisions=9), the top vertex selected,
#                          bpy.ops.transform.translate with proportional editing, SMOOTH falloff,
#                          proportional size covering REACH (a fraction of the surface)
#     import FILE REPEAT   bpy.ops.import_mesh.ply / .stl
#     export FILE REPEAT   import FILE, then bpy.ops.export_mesh.ply / .stl (binary) beside it
import math
import os
import sys
import time

import bmesh
import bpy

SUBDIVISIONS = 9


def fail(message):
    print("blender_steps: " + message, file=sys.stderr)
    sys.exit(1)


def report(step, times, count):
    wall, cpu = sorted(times[0]), sorted(times[1])
    print("%s %.2f %.2f %.2f %d %.2f" % (step, wall[0], wall[len(wall) // 2], wall[-1], count,
                                         cpu[len(cpu) // 2]))


def time_each(repeat, step):
    wall, cpu = [], []
    for i in range(repeat):
        cpu_start = time.process_time()
        start = time.perf_counter()
        step(i)
        wall.append(1000.0 * (time.perf_counter() - start))
        cpu.append(1000.0 * (time.process_time() - cpu_start))
    return wall, cpu


def empty_scene():
    for thing in list(bpy.data.objects):
        bpy.data.objects.remove(thing, do_unlink=True)
    for mesh in list(bpy.data.meshes):
        bpy.data.meshes.remove(mesh)


def triangles(obj):
    return sum(len(polygon.vertices) - 2 for polygon in obj.data.polygons)


# On a sphere of radius r the points within chord distance 2 r sqrt(f) of a point cover the
# fraction f of its surface.
def deform(reach, repeat):
    empty_scene()
    bpy.ops.mesh.primitive_ico_sphere_add(subdivisions=SUBDIVISIONS, radius=1.0)
    obj = bpy.context.active_object
    bpy.ops.object.mode_set(mode='EDIT')
    bpy.ops.mesh.select_mode(type='VERT')
    bpy.ops.mesh.select_all(action='DESELECT')
    edit = bmesh.from_edit_mesh(obj.data)
    top = max(edit.verts, key=lambda v: v.co.z)
    top.select_set(True)
    edit.select_flush_mode()
    edit.verts.ensure_lookup_table()
    bmesh.update_edit_mesh(obj.data)
    size = 2.0 * top.co.length * math.sqrt(reach) * (1.0 + 1e-6)
    moved = sum(1 for v in edit.verts if (v.co - top.co).length <= size)

    def translate(i):
        bpy.ops.transform.translate(value=(0.0, 0.0, 0.05 if i % 2 == 0 else -0.05),
                                    orient_type='GLOBAL', use_proportional_edit=True,
                                    proportional_edit_falloff='SMOOTH', proportional_size=size,
                                    use_proportional_connected=False,
                                    use_proportional_projected=False)

    rest = top.co.z
    apex = top.index
    times = time_each(repeat, translate)
    moved_by = bmesh.from_edit_mesh(obj.data).verts[apex].co.z - rest
    if abs(moved_by - (0.05 if repeat % 2 == 1 else 0.0)) > 1e-4:
        fail("the translates moved the selected vertex by %g" % moved_by)
    report("deform-all" if reach >= 1.0 else "deform-part", times, moved)


def import_operator(path):
    extension = os.path.splitext(path)[1].lower()
    if extension == ".ply":
        return lambda: bpy.ops.import_mesh.ply(filepath=path)
    if extension == ".stl":
        return lambda: bpy.ops.import_mesh.stl(filepath=path)
    fail("cannot import '%s': use .ply or .stl" % path)


def export_operator(path):
    if path.lower().endswith(".ply"):
        return lambda: bpy.ops.export_mesh.ply(filepath=path, use_ascii=False, use_normals=False,
                                               use_uv_coords=False, use_colors=False)
    return lambda: bpy.ops.export_mesh.stl(filepath=path, ascii=False)


def import_file(path, repeat):
    operator = import_operator(path)

    def load(_):
        empty_scene()
        operator()

    times = time_each(repeat, load)
    report("import", times, triangles(bpy.context.selected_objects[0]))


def export_file(path, repeat):
    empty_scene()
    import_operator(path)()
    obj = bpy.context.selected_objects[0]
    bpy.context.view_layer.objects.active = obj
    copy = os.path.join(os.path.dirname(path), "blender-export-" + os.path.basename(path))
    operator = export_operator(copy)
    times = time_each(repeat, lambda _: operator())
    report("export", times, triangles(obj))


def main(arguments):
    if len(arguments) == 3 and arguments[0] == "deform":
        deform(float(arguments[1]), int(arguments[2]))
    elif len(arguments) == 3 and arguments[0] == "import":
        import_file(arguments[1], int(arguments[2]))
    elif len(arguments) == 3 and arguments[0] == "export":
        export_file(arguments[1], int(arguments[2]))
    else:
        fail("usage: deform REACH REPEAT | import FILE REPEAT | export FILE REPEAT")


main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
