# Blender's exact boolean solver on the same OFF files as meshpro's booleans, headless:
#   blender -b --factory-startup -noaudio --python blender_boolean.py -- A.off B.off OPERATION REPETITIONS OUT.off
# OPERATION is union, intersection or difference. Each repetition copies the first object, adds a
# Boolean modifier (solver EXACT) against the second and applies it; only the apply is timed.
# Prints one line "seconds faces peak_mb" (the median apply, the result's faces, this process's
# peak memory) and writes the last result to OUT.off for the project's own checks.
import resource
import sys
import time

import bpy


def read_off(path):
    words = [w for line in open(path) for w in line.split("#", 1)[0].split()]
    i = 1 if words[0].endswith("OFF") else 0
    nv, nf = int(words[i]), int(words[i + 1])
    i += 3
    points = [(float(words[i + 3 * k]), float(words[i + 3 * k + 1]), float(words[i + 3 * k + 2])) for k in range(nv)]
    i += 3 * nv
    faces = []
    for _ in range(nf):
        n = int(words[i])
        faces.append(tuple(int(w) for w in words[i + 1:i + 1 + n]))
        i += 1 + n
    return points, faces


def make_object(name, path):
    points, faces = read_off(path)
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(points, [], faces)
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def write_off(mesh, path):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(mesh.vertices), len(mesh.polygons)))
        for v in mesh.vertices:
            out.write("%r %r %r\n" % tuple(v.co))
        for p in mesh.polygons:
            out.write("%d %s\n" % (len(p.vertices), " ".join(str(v) for v in p.vertices)))


def main():
    file_a, file_b, operation, repetitions, out_path = sys.argv[sys.argv.index("--") + 1:]
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    a, b = make_object("A", file_a), make_object("B", file_b)
    b.hide_set(True)
    mode = {"union": "UNION", "intersection": "INTERSECT", "difference": "DIFFERENCE"}[operation]
    times, result = [], None
    for _ in range(int(repetitions)):
        if result is not None:
            bpy.data.objects.remove(result)
        result = a.copy()
        result.data = a.data.copy()
        bpy.context.scene.collection.objects.link(result)
        modifier = result.modifiers.new("boolean", "BOOLEAN")
        modifier.operation, modifier.solver, modifier.object = mode, "EXACT", b
        bpy.context.view_layer.objects.active = result
        start = time.perf_counter()
        bpy.ops.object.modifier_apply(modifier="boolean")
        times.append(time.perf_counter() - start)
    write_off(result.data, out_path)
    times.sort()
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print("blender_boolean: %.6f %d %.1f" % (times[len(times) // 2], len(result.data.polygons), peak_mb))


main()
