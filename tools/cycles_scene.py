"""Rebuild a `walk-render still --dump-scene` JSON (schema walk-render-scene/1) in Blender
Cycles and render it. See docs/cycles.md for the mapping and every known mismatch.

    blender -b --factory-startup --python tools/cycles_scene.py -- SCENE.json OUT.png \
        --samples N [--time-limit S] [--threads 2] [--seed 1] [--exr OUT.exr] [--denoise]
        [--spheres points|mesh] [--sky-gain G] [--blend FILE.blend]

Writes OUT.png (view transform 'Standard', sRGB, 8 bit) and, with --exr, a linear
float RGB OpenEXR. Prints one line `CYCLES_RENDER_SECONDS <s>` (the wall-clock time of
bpy.ops.render.render, i.e. scene sync + path tracing, no Blender start-up, no file
writing) and `CYCLES_SAMPLES <n>`.

Coordinates: walk-render is y-up (x walking direction, z the walker's right); Blender is
z-up. (x, y, z)_walk -> (x, -z, y)_blender, a proper rotation (+90 deg about x).
"""
import argparse
import json
import math
import sys
import time

import bpy
import bmesh
from mathutils import Matrix, Vector

# Cycles' Preetham sky is Preetham's luminance in kcd/m^2 times 0.06 (its precompute
# scales the zenith luminance by 0.06), walk-render's is the same luminance times the
# JSON `scale` (0.045 by default). So the Background strength is scale / 0.06. The
# factor is checked by scripts/compare-cycles.sh's sky probe (docs/cycles.md).
CYCLES_PREETHAM_FACTOR = 0.06


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="cycles_scene.py")
    p.add_argument("scene")
    p.add_argument("out_png")
    p.add_argument("--samples", type=int, default=64)
    p.add_argument("--time-limit", type=float, default=0.0)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--exr", default="")
    p.add_argument("--denoise", action="store_true", help="OpenImageDenoise on (default off)")
    p.add_argument("--spheres", choices=["points", "mesh"], default="points",
                   help="points: exact spheres (a Geometry Nodes point cloud, which Cycles "
                        "intersects analytically); mesh: smooth UV spheres 96x48")
    p.add_argument("--sky-gain", type=float, default=None,
                   help="Background strength for a daylight sky (default: scale/0.06)")
    p.add_argument("--max-bounces", type=int, default=8)
    p.add_argument("--clamp", type=float, default=20.0,
                   help="sample_clamp_direct and _indirect (ours: --clamp 20); 0 = off")
    p.add_argument("--filter-glossy", type=float, default=1.0,
                   help="Cycles' filter glossy (its default 1.0); 0 = off")
    p.add_argument("--unbiased", action="store_true",
                   help="--clamp 0 --filter-glossy 0: Cycles' counterpart of walk-render --unbiased")
    p.add_argument("--blend", default="", help="also save the .blend here")
    args = p.parse_args(argv)
    if args.unbiased:
        args.clamp, args.filter_glossy = 0.0, 0.0
    return args


def w2b(v):
    """walk-render (y-up) -> Blender (z-up)."""
    return Vector((v[0], -v[2], v[1]))


def clear_scene():
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for coll in (bpy.data.meshes, bpy.data.materials, bpy.data.lights, bpy.data.cameras,
                 bpy.data.worlds, bpy.data.node_groups):
        for block in list(coll):
            coll.remove(block)


def make_material(m, index):
    mat = bpy.data.materials.new(m.get("name") or f"material_{index}")
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    color = list(m["color"]) + [1.0]
    rough = float(m.get("roughness", 0.5))
    kind = m["kind"]
    if kind == "diffuse":
        bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Color"].default_value = color
        bsdf.inputs["Roughness"].default_value = 0.0  # Lambert
    elif kind == "rough_plastic":
        bsdf = plastic_shader(nt, color, rough)
    else:
        bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
        bsdf.distribution = "GGX"
        bsdf.inputs["Base Color"].default_value = color
        bsdf.inputs["Roughness"].default_value = rough  # Cycles: GGX alpha = roughness^2, as ours
        bsdf.inputs["Specular Tint"].default_value = 0.0
        bsdf.inputs["Sheen"].default_value = 0.0
        bsdf.inputs["Clearcoat"].default_value = 0.0
        if kind == "rough_metal":
            bsdf.inputs["Metallic"].default_value = 1.0  # base colour = F0 (Schlick)
            bsdf.inputs["Specular"].default_value = 0.5
        else:
            raise SystemExit(f"cycles_scene.py: unknown material kind {kind!r}")
    nt.links.new(bsdf.outputs[0], out.inputs["Surface"])
    return mat


# walk-render's rough plastic (raytrace/bsdf.cpp) is a GGX coat (Schlick, F0 = 0.04, IOR
# 1.5) over a diffuse base that light enters and leaves through the coat:
#   f = f_GGX(wo, wi) + color/pi * (1 - F(wi)) * (1 - F(wo)).
# Principled v1 adds its diffuse unattenuated (15.6 % brighter figure). Cycles has no
# closure weighted by the light's direction, so (1 - F(wi)) is its cosine-weighted mean,
# 1 - F_mean with F_mean = F0 + (1 - F0)/21 (the mean of Schlick's (1 - mu)^5 against
# 2 mu d mu), and (1 - F(wo)) is exact, a Fresnel node (the true dielectric Fresnel at
# IOR 1.5, within 0.01 of Schlick's below 70 degrees) as the factor of a mix with nothing.
PLASTIC_F0 = 0.04
PLASTIC_F_MEAN = PLASTIC_F0 + (1.0 - PLASTIC_F0) / 21.0


def plastic_shader(nt, color, rough):
    coat = nt.nodes.new("ShaderNodeBsdfPrincipled")  # the coat alone: a black base
    coat.distribution = "GGX"
    coat.inputs["Base Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    coat.inputs["Metallic"].default_value = 0.0
    coat.inputs["Specular"].default_value = 0.5  # F0 = 0.08 * 0.5 = 0.04, IOR 1.5
    coat.inputs["IOR"].default_value = 1.5
    coat.inputs["Roughness"].default_value = rough
    coat.inputs["Specular Tint"].default_value = 0.0
    coat.inputs["Sheen"].default_value = 0.0
    coat.inputs["Clearcoat"].default_value = 0.0
    base = nt.nodes.new("ShaderNodeBsdfDiffuse")
    base.inputs["Color"].default_value = [c * (1.0 - PLASTIC_F_MEAN) for c in color[:3]] + [1.0]
    base.inputs["Roughness"].default_value = 0.0
    fresnel = nt.nodes.new("ShaderNodeFresnel")
    fresnel.inputs["IOR"].default_value = 1.5
    out_of_coat = nt.nodes.new("ShaderNodeMixShader")  # (1 - F(wo)) * base + F(wo) * nothing
    nt.links.new(fresnel.outputs["Fac"], out_of_coat.inputs["Fac"])
    nt.links.new(base.outputs[0], out_of_coat.inputs[1])
    both = nt.nodes.new("ShaderNodeAddShader")
    nt.links.new(out_of_coat.outputs[0], both.inputs[0])
    nt.links.new(coat.outputs[0], both.inputs[1])
    return both


def points_node_group(mat):
    """Geometry Nodes: mesh vertices -> a point cloud with radius from attribute 'radius',
    with material `mat` (a point cloud does not take the mesh's material slots)."""
    ng = bpy.data.node_groups.new(f"walk_spheres_{mat.name}", "GeometryNodeTree")
    ng.inputs.new("NodeSocketGeometry", "Geometry")
    ng.outputs.new("NodeSocketGeometry", "Geometry")
    nodes, links = ng.nodes, ng.links
    gin = nodes.new("NodeGroupInput")
    gout = nodes.new("NodeGroupOutput")
    to_points = nodes.new("GeometryNodeMeshToPoints")
    to_points.mode = "VERTICES"
    attr = nodes.new("GeometryNodeInputNamedAttribute")
    attr.data_type = "FLOAT"
    attr.inputs["Name"].default_value = "radius"
    links.new(gin.outputs[0], to_points.inputs["Mesh"])
    links.new(attr.outputs["Attribute"], to_points.inputs["Radius"])
    set_mat = nodes.new("GeometryNodeSetMaterial")
    set_mat.inputs["Material"].default_value = mat
    links.new(to_points.outputs["Points"], set_mat.inputs["Geometry"])
    links.new(set_mat.outputs["Geometry"], gout.inputs[0])
    return ng


def add_points_object(name, centers, radii, mat):
    """Exact spheres: one vertex each, turned into a Cycles point cloud (ray-sphere hits)."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([tuple(c) for c in centers], [], [])
    attr = mesh.attributes.new("radius", "FLOAT", "POINT")
    attr.data.foreach_set("value", radii)
    mesh.materials.append(mat)
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    mod = obj.modifiers.new("spheres", "NODES")
    mod.node_group = points_node_group(mat)
    return obj


def add_uv_sphere(bm, center, radius):
    m = Matrix.Translation(center)
    bmesh.ops.create_uvsphere(bm, u_segments=96, v_segments=48, radius=radius, matrix=m)


def add_open_cylinder(bm, a, b, radius, segments=96):
    """The side of a capsule: an open cylinder a-b (the round ends are spheres)."""
    axis = b - a
    length = axis.length
    if length < 1e-9:
        return
    z = axis / length
    helper = Vector((1, 0, 0)) if abs(z.x) < 0.9 else Vector((0, 1, 0))
    x = z.cross(helper).normalized()
    y = z.cross(x)
    ring_a, ring_b = [], []
    for i in range(segments):
        t = 2 * math.pi * i / segments
        d = (math.cos(t) * x + math.sin(t) * y) * radius
        ring_a.append(bm.verts.new(a + d))
        ring_b.append(bm.verts.new(b + d))
    for i in range(segments):
        j = (i + 1) % segments
        bm.faces.new((ring_a[i], ring_a[j], ring_b[j], ring_b[i]))


def build_primitives(scene_json, materials, sphere_mode):
    step = scene_json["time_steps"][0]  # motion blur is not mapped: the first time step
    by_mat = {}  # material index -> ([centres], [radii]) of exact spheres
    meshes = {}  # material index -> bmesh
    def bm_for(i):
        if i not in meshes:
            meshes[i] = bmesh.new()
        return meshes[i]
    def sphere(i, c, r):
        if sphere_mode == "points":
            cs, rs = by_mat.setdefault(i, ([], []))
            cs.append(c)
            rs.append(r)
        else:
            add_uv_sphere(bm_for(i), c, r)
    for s in step.get("spheres", []):
        sphere(s["material"], w2b(s["center"]), float(s["radius"]))
    for c in step.get("capsules", []):
        a, b, r, i = w2b(c["a"]), w2b(c["b"]), float(c["radius"]), c["material"]
        add_open_cylinder(bm_for(i), a, b, r)
        sphere(i, a, r)
        sphere(i, b, r)
    for i, (cs, rs) in by_mat.items():
        add_points_object(f"spheres_{i}", cs, rs, materials[i])
    for i, bm in meshes.items():
        mesh = bpy.data.meshes.new(f"mesh_{i}")
        bm.to_mesh(mesh)
        bm.free()
        for poly in mesh.polygons:
            poly.use_smooth = True
        mesh.materials.append(materials[i])
        obj = bpy.data.objects.new(f"mesh_{i}", mesh)
        bpy.context.scene.collection.objects.link(obj)


def build_ground(ground, mats_json):
    if not ground or not ground.get("enabled", True):
        return
    h = float(ground.get("height", 0.0))
    size = float(ground.get("checker_size", 0.25))
    ia = ground["material_a"]
    ib = ground.get("material_b", ia)
    half = 2000.0  # walk-render's ground is a 4 km quad
    mesh = bpy.data.meshes.new("ground")
    mesh.from_pydata([(-half, -half, h), (half, -half, h), (half, half, h), (-half, half, h)],
                     [], [(0, 1, 2, 3)])
    mat = bpy.data.materials.new("ground")
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    def bsdf_copy(m):
        # Build the same BSDF inside this tree.
        tmp = make_material(m, 0)
        src = [n for n in tmp.node_tree.nodes if n.type != "OUTPUT_MATERIAL"][0]
        dst = nt.nodes.new(src.bl_idname)
        if hasattr(src, "distribution"):
            dst.distribution = src.distribution
        for si, di in zip(src.inputs, dst.inputs):
            if hasattr(si, "default_value"):
                di.default_value = si.default_value
        bpy.data.materials.remove(tmp)
        return dst
    sa, sb = bsdf_copy(mats_json[ia]), bsdf_copy(mats_json[ib])
    if size > 0 and ia != ib:
        # parity of floor(x/size) + floor(z/size), z_walk = -y_blender: odd -> material_b
        geo = nt.nodes.new("ShaderNodeNewGeometry")
        sep = nt.nodes.new("ShaderNodeSeparateXYZ")
        nt.links.new(geo.outputs["Position"], sep.inputs[0])
        def math_node(op, a, b=None, value=None):
            n = nt.nodes.new("ShaderNodeMath")
            n.operation = op
            for k, v in enumerate((a, b)):
                if v is None:
                    continue
                if isinstance(v, (int, float)):
                    n.inputs[k].default_value = v
                else:
                    nt.links.new(v, n.inputs[k])
            return n.outputs[0]
        fx = math_node("FLOOR", math_node("DIVIDE", sep.outputs["X"], size))
        fz = math_node("FLOOR", math_node("DIVIDE", sep.outputs["Y"], -size))
        s = math_node("ADD", fx, fz)
        parity = math_node("SUBTRACT", s, math_node("MULTIPLY", math_node("FLOOR", math_node("MULTIPLY", s, 0.5)), 2.0))
        mix = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(parity, mix.inputs["Fac"])
        nt.links.new(sa.outputs[0], mix.inputs[1])
        nt.links.new(sb.outputs[0], mix.inputs[2])
        nt.links.new(mix.outputs[0], out.inputs["Surface"])
    else:
        nt.links.new(sa.outputs[0], out.inputs["Surface"])
    # footprints (tinted discs) are not mapped: see docs/cycles.md
    mesh.materials.append(mat)
    obj = bpy.data.objects.new("ground", mesh)
    bpy.context.scene.collection.objects.link(obj)


def build_world(sky, gain_override):
    world = bpy.data.worlds.new("sky")
    bpy.context.scene.world = world
    world.use_nodes = True
    nt = world.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputWorld")
    bg = nt.nodes.new("ShaderNodeBackground")
    nt.links.new(bg.outputs[0], out.inputs["Surface"])
    kind = sky["kind"]
    if kind == "uniform":
        bg.inputs["Color"].default_value = list(sky.get("uniform", [0.45] * 3)) + [1]
        bg.inputs["Strength"].default_value = 1.0
    elif kind == "gradient":
        # mix(horizon, zenith, sqrt(y)) above the horizon, `below` under it
        tc = nt.nodes.new("ShaderNodeTexCoord")
        sep = nt.nodes.new("ShaderNodeSeparateXYZ")
        nt.links.new(tc.outputs["Generated"], sep.inputs[0])  # world: the ray direction
        up = nt.nodes.new("ShaderNodeMath"); up.operation = "MAXIMUM"
        nt.links.new(sep.outputs["Z"], up.inputs[0]); up.inputs[1].default_value = 0.0
        sq = nt.nodes.new("ShaderNodeMath"); sq.operation = "SQRT"
        nt.links.new(up.outputs[0], sq.inputs[0])
        mix = nt.nodes.new("ShaderNodeMix"); mix.data_type = "RGBA"
        nt.links.new(sq.outputs[0], mix.inputs["Factor"])
        mix.inputs[6].default_value = list(sky.get("horizon", [0.85, 0.9, 1.0])) + [1]
        mix.inputs[7].default_value = list(sky.get("zenith", [0.25, 0.45, 0.95])) + [1]
        below = nt.nodes.new("ShaderNodeMath"); below.operation = "LESS_THAN"
        nt.links.new(sep.outputs["Z"], below.inputs[0]); below.inputs[1].default_value = 0.0
        mix2 = nt.nodes.new("ShaderNodeMix"); mix2.data_type = "RGBA"
        nt.links.new(below.outputs[0], mix2.inputs["Factor"])
        nt.links.new(mix.outputs[2], mix2.inputs[6])
        mix2.inputs[7].default_value = list(sky.get("below", [0.2, 0.19, 0.18])) + [1]
        nt.links.new(mix2.outputs[2], bg.inputs["Color"])
        bg.inputs["Strength"].default_value = 1.0
    elif kind == "daylight":
        tex = nt.nodes.new("ShaderNodeTexSky")
        tex.sky_type = "PREETHAM"
        tex.turbidity = float(sky.get("turbidity", 3.0))
        tex.sun_direction = w2b(sky.get("sun_direction", [0, 1, 0])).normalized()
        nt.links.new(tex.outputs["Color"], bg.inputs["Color"])
        scale = float(sky.get("scale", 1.0))
        gain = gain_override if gain_override is not None else scale / CYCLES_PREETHAM_FACTOR
        bg.inputs["Strength"].default_value = gain
        print(f"CYCLES_SKY_GAIN {gain:.6g}")
    else:
        raise SystemExit(f"cycles_scene.py: unknown sky kind {kind!r}")


def build_sun(sun):
    if not sun:
        return
    irr = [float(v) for v in sun.get("irradiance", [3, 3, 3])]
    strength = max(irr)
    light = bpy.data.lights.new("sun", "SUN")
    light.energy = strength  # W/m^2: irradiance on a surface facing the sun
    light.color = [v / strength for v in irr] if strength > 0 else [1, 1, 1]
    light.angle = 2.0 * float(sun.get("angular_radius", 0.0047))
    obj = bpy.data.objects.new("sun", light)
    bpy.context.scene.collection.objects.link(obj)
    d = w2b(sun["direction"]).normalized()  # towards the sun; a sun lamp shines along -Z
    obj.rotation_mode = "QUATERNION"
    obj.rotation_quaternion = d.to_track_quat("Z", "Y")


def build_rect_lights(lights):
    for k, rl in enumerate(lights or []):
        corner, eu, ev = w2b(rl["corner"]), w2b(rl["edge_u"]), w2b(rl["edge_v"])
        n = eu.cross(ev)
        area = n.length
        light = bpy.data.lights.new(f"rect_{k}", "AREA")
        light.shape = "RECTANGLE"
        light.size, light.size_y = eu.length, ev.length
        rad = [float(v) for v in rl.get("radiance", [1, 1, 1])]
        peak = max(rad) or 1.0
        # Cycles: an area light of power P [W] has radiance P / (pi * area)  (unverified)
        light.energy = peak * math.pi * area
        light.color = [v / peak for v in rad]
        obj = bpy.data.objects.new(f"rect_{k}", light)
        bpy.context.scene.collection.objects.link(obj)
        x, z = eu.normalized(), n.normalized()
        y = z.cross(x)
        m = Matrix((x, y, z)).transposed().to_4x4()  # area lights emit along -Z: flip below
        m = m @ Matrix.Rotation(math.pi, 4, "X")
        m.translation = corner + 0.5 * (eu + ev)
        obj.matrix_world = m


def build_camera(cam, image):
    eye, target = w2b(cam["eye"]), w2b(cam["target"])
    if cam.get("travel"):
        # A tracking camera moves over the shutter; like the figure (the first time step
        # only), it is placed where it is when the shutter opens.
        shift = w2b(cam["travel"][0])
        eye, target = eye + shift, target + shift
    up = w2b(cam.get("up", [0, 1, 0]))
    fwd = (target - eye).normalized()
    right = fwd.cross(up).normalized()
    true_up = right.cross(fwd)
    rot = Matrix((right, true_up, -fwd)).transposed().to_4x4()
    rot.translation = eye
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.sensor_height = 24.0
    vfov = math.radians(float(cam.get("vfov_degrees", 30.0)))
    data.lens = data.sensor_height / (2.0 * math.tan(vfov / 2.0))
    data.clip_start, data.clip_end = 0.001, 10000.0
    ap = float(cam.get("aperture_radius", 0.0))
    if ap > 0:
        data.dof.use_dof = True
        fd = float(cam.get("focus_distance", 0.0)) or (target - eye).length
        data.dof.focus_distance = fd
        # Cycles: lens radius = focal length [m] / (2 f-stop); blades 0 = a round lens
        data.dof.aperture_fstop = (data.lens * 1e-3) / (2.0 * ap)
        data.dof.aperture_blades = 0
    obj = bpy.data.objects.new("camera", data)
    bpy.context.scene.collection.objects.link(obj)
    obj.matrix_world = rot
    bpy.context.scene.camera = obj


def configure_render(args, image):
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    cy.samples = args.samples
    cy.time_limit = args.time_limit
    cy.use_adaptive_sampling = False  # fixed samples per pixel (ours: --noise 0)
    cy.use_denoising = bool(args.denoise)
    if args.denoise:
        import _cycles
        if not getattr(_cycles, "with_openimagedenoise", False):
            print("CYCLES_NO_OIDN this Blender was built without OpenImageDenoise")
            sys.exit(3)
        cy.denoiser = "OPENIMAGEDENOISE"
    cy.seed = args.seed
    cy.use_animated_seed = False
    cy.max_bounces = args.max_bounces
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = args.max_bounces
    cy.volume_bounces = 0
    cy.transparent_max_bounces = args.max_bounces
    cy.sample_clamp_direct = args.clamp
    cy.sample_clamp_indirect = args.clamp
    cy.blur_glossy = args.filter_glossy  # 'Filter Glossy' in the UI
    cy.pixel_filter_type = "GAUSSIAN"
    cy.filter_width = 2.0  # Cycles' Gaussian has sigma = width / 4: 0.5 px, as ours
    if hasattr(cy, "use_light_tree"):
        cy.use_light_tree = False  # (not in 3.4) ours samples each light once
    scene.render.threads_mode = "FIXED"
    scene.render.threads = args.threads
    scene.render.resolution_x = int(image.get("width", 1280))
    scene.render.resolution_y = int(image.get("height", 720))
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.render.use_persistent_data = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.display_settings.display_device = "sRGB"
    scene.render.dither_intensity = 0.0


def main():
    args = parse_args()
    with open(args.scene) as f:
        sj = json.load(f)
    if sj.get("schema") != "walk-render-scene/1":
        raise SystemExit("cycles_scene.py: not a walk-render-scene/1 file")
    clear_scene()
    scene = bpy.context.scene
    mats = [make_material(m, i) for i, m in enumerate(sj["materials"])]
    build_primitives(sj, mats, args.spheres)
    build_ground(sj.get("ground"), sj["materials"])
    build_world(sj["sky"], args.sky_gain)
    build_sun(sj.get("sun"))
    build_rect_lights(sj.get("rect_lights"))
    build_camera(sj["camera"], sj.get("image", {}))
    configure_render(args, sj.get("image", {}))
    if args.blend:
        bpy.ops.wm.save_as_mainfile(filepath=args.blend)
    t0 = time.perf_counter()
    bpy.ops.render.render()
    seconds = time.perf_counter() - t0
    print(f"CYCLES_RENDER_SECONDS {seconds:.4f}")
    print(f"CYCLES_SAMPLES {scene.cycles.samples}")
    result = bpy.data.images["Render Result"]
    settings = scene.render.image_settings
    settings.file_format = "PNG"
    settings.color_mode = "RGB"
    settings.color_depth = "8"
    result.save_render(args.out_png, scene=scene)
    if args.exr:
        settings.file_format = "OPEN_EXR"
        settings.color_mode = "RGB"
        settings.color_depth = "32"
        settings.exr_codec = "ZIP"
        result.save_render(args.exr, scene=scene)


main()
