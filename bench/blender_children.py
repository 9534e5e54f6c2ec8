# SPDX-License-Identifier: GPL-3.0-or-later
# Blender's side of bench/warm_run.py: the time Blender takes to interpolate 10,000 hair children
# (100 guides on the head's scalp, 100 interpolated children each, 64 segments per path: about
# the 60 nodes per strand of bench/warm_run.py's document).
# Run: blender -b --factory-startup --python bench/blender_children.py -- HEAD.obj [TRIALS]
# Prints one line per trial: "children N seconds S".
import sys
import time

import bpy

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
head = argv[0]
trials = int(argv[1]) if len(argv) > 1 else 3

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=head, import_vertex_groups=True)
ob = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = ob
ob.modifiers.new("hair", 'PARTICLE_SYSTEM')
psys = ob.particle_systems[0]
settings = psys.settings
settings.type = 'HAIR'
settings.count = 100
settings.hair_length = 0.2
settings.hair_step = 50  # guide segments (Blender's most)
settings.display_step = 6  # 2^6 = 64 segments per interpolated path
if "scalp" in ob.vertex_groups:
    psys.vertex_group_density = "scalp"
depsgraph = bpy.context.evaluated_depsgraph_get()
depsgraph.update()
for _ in range(trials):
    settings.child_type = 'NONE'
    depsgraph.update()
    start = time.perf_counter()
    settings.child_type = 'INTERPOLATED'
    settings.child_nbr = 100
    settings.rendered_child_count = 100
    depsgraph.update()
    evaluated = ob.evaluated_get(depsgraph)
    children = len(evaluated.particle_systems[0].child_particles)
    # Reading the last child's tip makes sure its path was interpolated.
    evaluated.particle_systems[0].co_hair(evaluated, particle_no=100 + children - 1, step=6)
    print(f"children {children} seconds {time.perf_counter() - start:.4f}", flush=True)
