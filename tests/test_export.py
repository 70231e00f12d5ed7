"""The exporter (evaluated depsgraph → Cycles XML) against Blender's sync code and the reader.

- every attribute it writes is a socket the 4.3 reader knows (unknown ones are ignored without a
  word, so a misspelt name would silently change the scene);
- the standalone reads the file without an "Unknown …" complaint;
- lights, meshes, instances, materials and the camera carry the values blender/*.cpp sets;
- what it cannot export is a warning that names the object and node.
"""
from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import bpy
import pytest

from conftest import BUILD, REPO

from light_tree_ab import compare, runner
from light_tree_ab.export import cycles_nodes
from light_tree_ab.export.scene import export_depsgraph
from light_tree_ab.export.world import guided_sky_sun
from light_tree_ab.export.shaders import Graph

SRC = BUILD / "src" / "unpatched" / "intern" / "cycles"
_SOCKET = re.compile(r"\bSOCKET_(?:IN_|OUT_)?[A-Z0-9_]+\(\s*([\w.]+)\s*,")


def _sockets(cpp: str, node: str) -> set[str]:
    text = (SRC / "scene" / cpp).read_text()
    start = text.index(f"NODE_DEFINE({node})")
    end = text.find("NODE_DEFINE(", start + 1)
    return set(_SOCKET.findall(text[start:end if end > 0 else None])) | {"name"}


def _material(name: str) -> tuple[bpy.types.Material, bpy.types.NodeTree]:
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    tree = mat.node_tree
    tree.nodes.clear()
    tree.nodes.new("ShaderNodeOutputMaterial").name = "Output"
    return mat, tree


def _many_nodes() -> bpy.types.Material:
    """Principled, Diffuse, Glossy, Emission, Mix/Add Shader, Image Texture, Blackbody,
    Mapping, Texture Coordinate, a reroute and a node group, all linked."""
    mat, tree = _material("Many")
    n = tree.nodes.new
    coord, mapping = n("ShaderNodeTexCoord"), n("ShaderNodeMapping")
    img = n("ShaderNodeTexImage")
    img.image = bpy.data.images.new("Checker", 16, 16)
    img.image.generated_type = "UV_GRID"
    principled, diffuse, glossy = (n("ShaderNodeBsdfPrincipled"), n("ShaderNodeBsdfDiffuse"),
                                   n("ShaderNodeBsdfAnisotropic"))
    emission, blackbody = n("ShaderNodeEmission"), n("ShaderNodeBlackbody")
    mix, add, reroute = n("ShaderNodeMixShader"), n("ShaderNodeAddShader"), n("NodeReroute")
    inner_mix = n("ShaderNodeMixShader")
    group_tree = bpy.data.node_groups.new("Tint", "ShaderNodeTree")
    group_tree.interface.new_socket("Color", in_out="INPUT", socket_type="NodeSocketColor")
    group_tree.interface.new_socket("Color", in_out="OUTPUT", socket_type="NodeSocketColor")
    g_in, g_out = group_tree.nodes.new("NodeGroupInput"), group_tree.nodes.new("NodeGroupOutput")
    invert = group_tree.nodes.new("ShaderNodeInvert")
    group_tree.links.new(g_in.outputs[0], invert.inputs["Color"])
    group_tree.links.new(invert.outputs["Color"], g_out.inputs[0])
    group = n("ShaderNodeGroup")
    group.node_tree = group_tree
    L = tree.links.new
    L(coord.outputs["UV"], mapping.inputs["Vector"])
    L(mapping.outputs["Vector"], img.inputs["Vector"])
    L(img.outputs["Color"], reroute.inputs[0])
    L(reroute.outputs[0], principled.inputs["Base Color"])
    L(img.outputs["Color"], group.inputs[0])
    L(group.outputs[0], diffuse.inputs["Color"])
    L(blackbody.outputs["Color"], emission.inputs["Color"])
    L(principled.outputs["BSDF"], mix.inputs[1])
    L(diffuse.outputs["BSDF"], inner_mix.inputs[1])
    L(glossy.outputs["BSDF"], inner_mix.inputs[2])
    L(inner_mix.outputs["Shader"], mix.inputs[2])
    L(mix.outputs["Shader"], add.inputs[0])
    L(emission.outputs["Emission"], add.inputs[1])
    L(add.outputs["Shader"], tree.nodes["Output"].inputs["Surface"])
    return mat


def _light(name, kind, location, rotation=(0, 0, 0), **props) -> bpy.types.Object:
    data = bpy.data.lights.new(name, kind)
    for key, value in props.items():
        setattr(data, key, value)
    ob = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(ob)
    ob.location, ob.rotation_euler = location, rotation
    return ob


@pytest.fixture()
def scene(tmp_path: Path) -> bpy.types.Scene:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    sc.render.resolution_x, sc.render.resolution_y = 40, 30
    sc.cycles.samples = 1
    sc.cycles.use_denoising = False
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    sc.collection.objects.link(cam)
    cam.location, cam.rotation_euler = (0, -6, 2), (math.radians(75), 0, 0)
    sc.camera = cam
    world = bpy.data.worlds.new("World")
    world.use_nodes = True
    sc.world = world
    return sc


def _populate(sc: bpy.types.Scene) -> None:
    bpy.ops.mesh.primitive_uv_sphere_add(segments=12, ring_count=6)
    sphere = bpy.context.active_object
    sphere.data.materials.append(_many_nodes())
    sphere.data.materials.append(bpy.data.materials.new("Plain"))
    for i, poly in enumerate(sphere.data.polygons):
        poly.material_index = i % 2
        poly.use_smooth = i % 3 == 0
    # Three instances of a collection holding a cube.
    coll = bpy.data.collections.new("Props")
    bpy.ops.mesh.primitive_cube_add(size=0.5, location=(0, 0, 0))
    cube = bpy.context.active_object
    for c in cube.users_collection:
        c.objects.unlink(cube)
    coll.objects.link(cube)
    for i in range(3):
        inst = bpy.data.objects.new(f"Instance{i}", None)
        inst.instance_type, inst.instance_collection = "COLLECTION", coll
        inst.location = (2.0 * (i - 1), 1.5, 0)
        sc.collection.objects.link(inst)
    _light("Point", "POINT", (1, -1, 3), energy=100, color=(1.0, 0.5, 0.25),
           shadow_soft_size=0.2, use_soft_falloff=False)
    spot = _light("Spot", "SPOT", (-2, -2, 3), (0.6, 0, -0.5), energy=300,
                  spot_size=math.radians(40), spot_blend=0.4)
    spot.scale = (1.0, 0.5, 1.0)
    area = _light("Area", "AREA", (0, -2, 3), (0.4, 0, 0), energy=50, shape="ELLIPSE", size=1.5,
                  size_y=0.5, spread=math.radians(90))
    area.visible_camera = False
    area.data.cycles.use_multiple_importance_sampling = False
    area.data.cycles.max_bounces = 3
    _light("Sun", "SUN", (0, 0, 5), (0.3, 0.2, 0), energy=2, angle=math.radians(4))
    # World: Environment Texture through Mapping and Texture Coordinate.
    tree = sc.world.node_tree
    env = tree.nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.new("Sky", 32, 16, float_buffer=True)
    coord, mapping = tree.nodes.new("ShaderNodeTexCoord"), tree.nodes.new("ShaderNodeMapping")
    tree.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
    tree.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    tree.links.new(env.outputs["Color"], tree.nodes["Background"].inputs["Color"])


def _export(sc, tmp_path):
    return export_depsgraph(bpy.context.evaluated_depsgraph_get(), tmp_path / "scene.xml")


def test_every_attribute_is_a_socket_the_reader_knows(scene, tmp_path):
    _populate(scene)
    result = _export(scene, tmp_path)
    root = ET.parse(result.path).getroot()
    known = {"light": _sockets("light.cpp", "Light"), "camera": _sockets("camera.cpp", "Camera"),
             "integrator": _sockets("integrator.cpp", "Integrator"),
             "film": _sockets("film.cpp", "Film"),
             "background": _sockets("background.cpp", "Background"),
             "object": _sockets("object.cpp", "Object"),
             "shader": _sockets("shader.cpp", "Shader"),
             "transform": {"matrix"}, "state": {"shader", "object", "interpolation"},
             "mesh": {"P", "nverts", "verts", "N", "UV"}, "connect": {"from", "to"}}
    known["camera"] |= {"width", "height"}  # read by xml_read_camera() itself
    checked = 0
    for parent in root.iter():
        for el in parent:
            if parent.tag in ("shader", "background") and el.tag != "connect":
                node = cycles_nodes.NODES["background_shader" if el.tag == "background"
                                          else el.tag]
                names = {i for i, _ in node["inputs"].values()} | set(node["params"]) | {"name"}
            else:
                names = known[el.tag]
            unknown = set(el.attrib) - names
            assert not unknown, f"<{el.tag}> attributes the reader ignores: {sorted(unknown)}"
            checked += len(el.attrib)
    assert checked > 200


def test_reader_accepts_the_export(scene, tmp_path, patched):
    _populate(scene)
    result = _export(scene, tmp_path)
    done = runner.render(runner.RenderJob(result.path, tmp_path / "out.exr", 1, 0,
                                          binary=patched))
    complaints = [line for line in done.log.splitlines()
                  if "Unknown" in line or "Invalid" in line or "not found" in line]
    assert not complaints, complaints
    assert (tmp_path / "images" / "Checker.png").is_file()   # the generated image, written


def test_lights_mirror_blender_sync(scene, tmp_path):
    _populate(scene)
    result = _export(scene, tmp_path)
    assert {"point", "spot", "area_spread", "sun", "mesh", "background"} <= result.light_kinds
    lights = {el.get("light_type"): el for el in ET.parse(result.path).getroot().iter("light")}
    f = lambda el, key: [float(v) for v in el.get(key).split()]  # noqa: E731
    point = lights["point"]
    assert f(point, "strength") == pytest.approx([100.0, 50.0, 25.0])   # colour × energy
    assert point.get("is_sphere") == "true" and f(point, "size") == pytest.approx([0.2])
    spot = lights["spot"]
    assert f(spot, "spot_angle") == pytest.approx([math.radians(40)])
    assert f(spot, "spot_smooth") == pytest.approx([0.4])
    ob = bpy.data.objects["Spot"]
    rows = [list(r) for r in ob.matrix_world][:3]
    assert f(spot, "tfm") == pytest.approx([v for r in rows for v in r], abs=1e-6)  # scale kept
    area = lights["area"]
    assert area.get("ellipse") == "true"
    assert (f(area, "sizeu"), f(area, "sizev"), f(area, "size")) == \
        (pytest.approx([1.5]), pytest.approx([0.5]), pytest.approx([1.0]))
    assert f(area, "spread") == pytest.approx([math.radians(90)])
    assert area.get("use_camera") == "false" and area.get("use_mis") == "false"
    assert area.get("max_bounces") == "3"
    assert f(lights["distant"], "angle") == pytest.approx([math.radians(4)])
    assert lights["background"].get("use_mis") == "true"


def test_meshes_instances_and_material_slots(scene, tmp_path):
    _populate(scene)
    root = ET.parse(_export(scene, tmp_path).path).getroot()
    names = [el.get("name") for el in root.iter("object")]
    # Mixed smooth and flat faces make corner-domain normals: Blender splits the faces and
    # marks every triangle smooth (object_to_mesh(), create_mesh()), one part per slot. The
    # cube (all flat: face-domain normals) is flat, once per instance.
    sphere = bpy.data.objects["Sphere"].data
    assert sphere.normals_domain == "CORNER"
    assert sorted(n for n in names if n.startswith("Sphere")) == ["Sphere.0.smooth",
                                                                  "Sphere.1.smooth"]
    assert sorted(n for n in names if n.startswith("Cube")) == \
        ["Cube.0.flat", "Cube.0.flat.2", "Cube.0.flat.3"]
    sphere.calc_loop_triangles()
    states = [s for s in root.iter("state") if (s.get("object") or "").startswith("Sphere")]
    tris = sum(len(s.find("mesh").get("nverts").split()) for s in states)
    assert tris == len(sphere.loop_triangles)
    for s in states:
        mesh = s.find("mesh")
        assert ("N" in mesh.attrib) == (s.get("interpolation") == "smooth")
        assert len(mesh.get("UV").split()) == 6 * len(mesh.get("nverts").split())
    shaders = {s.get("shader") for s in states}
    assert shaders == {"material/Many", "material/Plain"}


def test_material_links_follow_blender_sockets(scene, tmp_path):
    _populate(scene)
    root = ET.parse(_export(scene, tmp_path).path).getroot()
    shader = next(s for s in root.iter("shader") if s.get("name") == "material/Many")
    links = {(c.get("from"), c.get("to")) for c in shader.iter("connect")}
    by_tag = {el.tag: el.get("name") for el in shader if el.tag != "connect"}
    mixes = [el.get("name") for el in shader if el.tag == "mix_closure"]
    outer = next(m for m in mixes if (f"{m} closure", f"{by_tag['add_closure']} closure1") in links)
    inner = next(m for m in mixes if (f"{m} closure", f"{outer} closure2") in links)
    # The reroute is resolved to its source; the group's Invert is inlined.
    assert (f"{by_tag['image_texture']} color", f"{by_tag['principled_bsdf']} base_color") in links
    assert (f"{by_tag['invert']} color", f"{by_tag['diffuse_bsdf']} color") in links
    assert (f"{by_tag['image_texture']} color", f"{by_tag['invert']} color") in links
    assert (f"{by_tag['glossy_bsdf']} BSDF", f"{inner} closure2") in links
    assert (f"{by_tag['diffuse_bsdf']} BSDF", f"{inner} closure1") in links
    assert (f"{by_tag['add_closure']} closure", "output surface") in links
    assert (f"{by_tag['mapping']} vector", f"{by_tag['image_texture']} vector") in links


def test_unsupported_things_are_named_in_warnings(scene, tmp_path):
    mat, tree = _material("Odd")
    ies = tree.nodes.new("ShaderNodeTexIES")
    ies.name = "MyIES"
    emission = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(ies.outputs["Fac"], emission.inputs["Strength"])
    tree.links.new(emission.outputs["Emission"], tree.nodes["Output"].inputs["Surface"])
    bpy.ops.mesh.primitive_plane_add()
    bpy.context.active_object.data.materials.append(mat)
    scene.camera.data.shift_x = 0.1
    scene.cycles.use_denoising = True
    warnings = _export(scene, tmp_path).warnings
    assert any("material 'Odd'" in w and "'MyIES'" in w for w in warnings), warnings
    assert any("shift" in w and "Camera" in w for w in warnings), warnings
    assert any("denois" in w for w in warnings), warnings


@pytest.mark.parametrize("fit, ortho", [("AUTO", False), ("VERTICAL", False), ("AUTO", True)])
def test_camera_field_of_view_and_orthographic_extent(scene, tmp_path, fit, ortho):
    cam = scene.camera.data
    cam.sensor_fit = fit
    if ortho:
        cam.type, cam.ortho_scale = "ORTHO", 5.0
    root = ET.parse(_export(scene, tmp_path).path).getroot()
    el = root.find(".//camera")
    m = [float(v) for v in root.find(".//transform").get("matrix").split()]
    if ortho:
        # Column 0 scaled to the half height: 5/2 × 30/40 for the auto viewplane's ±1.
        assert math.hypot(*m[0:3]) == pytest.approx(5.0 / 2 * 30 / 40, rel=1e-6)
        assert el.get("camera_type") == "orthographic"
    else:
        # The reader's ±1 side is the 30-pixel height: the fov spans what Blender shows there,
        # 2·atan(half sensor / lens) scaled to the height by the fit.
        half = cam.sensor_width / 2 / cam.lens * 30 / 40 if fit == "AUTO" else \
            cam.sensor_height / 2 / cam.lens
        assert float(el.get("fov")) == pytest.approx(2 * math.atan(half), rel=1e-6)


@pytest.mark.parametrize("vector,guided", [(None, True), ("coord generated", True),
                                           ("coord object", False), ("map vector", False)])
def test_guided_sky_sun(vector, guided):
    """`sky_sun` (which `exact` re-weighs) is a world whose one Nishita sun disc Cycles samples on
    its own: Vector unlinked or straight from Texture Coordinate ▸ Generated (light.cpp)."""
    sky = ("sky_texture", "sky", {"sky_type": "nishita_improved", "sun_disc": True})
    nodes = [("texture_coordinate", "coord", {}), ("mapping", "map", {}), sky,
             ("background", "bg", {})]
    links = [("sky color", "bg color")] + ([(vector, "sky vector")] if vector else [])
    assert guided_sky_sun(Graph(nodes, links)) == guided
    no_disc = ("sky_texture", "sky", {"sky_type": "nishita_improved", "sun_disc": False})
    assert not guided_sky_sun(Graph([no_disc], []))
    hosek = ("sky_texture", "sky", {"sky_type": "hosek_wilkie", "sun_disc": True})
    assert not guided_sky_sun(Graph([hosek], []))
    two = [sky, ("sky_texture", "sky2", sky[2])]
    assert not guided_sky_sun(Graph(two, []))


@pytest.mark.parametrize("world", ["constant", "noise", "nishita_sun_disc", "nishita_generated"])
def test_a_world_texture_with_its_vector_unlinked_varies_in_space(scene, tmp_path, world):
    """Cycles links a texture's unlinked Vector to default coordinates (ShaderGraph::
    default_inputs), so the world varies in space and keeps its tree light: `background`, and
    `sky_sun` for a Nishita sky with its sun disc, whose Vector Blender leaves unavailable. A
    constant world has no tree light."""
    tree = scene.world.node_tree
    bg = tree.nodes["Background"]
    if world == "noise":
        tex = tree.nodes.new("ShaderNodeTexNoise")
        tree.links.new(tex.outputs["Color"], bg.inputs["Color"])
    elif world != "constant":
        tex = tree.nodes.new("ShaderNodeTexSky")
        items = {i.identifier for i in tex.bl_rna.properties["sky_type"].enum_items}
        # 4.3's Nishita sky is 5.0's single-scattering one (export/compat.py).
        tex.sky_type = "SINGLE_SCATTERING" if "SINGLE_SCATTERING" in items else "NISHITA"
        tex.sun_disc = world == "nishita_sun_disc"
        assert tex.inputs[0].enabled == (world == "nishita_generated")
        if world == "nishita_generated":
            coord = tree.nodes.new("ShaderNodeTexCoord")
            tree.links.new(coord.outputs["Generated"], tex.inputs[0])
        tree.links.new(tex.outputs["Color"], bg.inputs["Color"])
    kinds = _export(scene, tmp_path).light_kinds
    assert ("background" in kinds) == (world != "constant")
    assert ("sky_sun" in kinds) == (world == "nishita_sun_disc")


@pytest.mark.parametrize("colour", ["constant", "blackbody", "checker"])
def test_mesh_textured_kind(scene, tmp_path, colour):
    """A mesh light whose Emission colour is a texture is `mesh_textured`, which `exact` weighs
    triangle by triangle; a constant colour, or a Blackbody of fixed temperature (which Cycles
    folds into a constant), is only `mesh`."""
    textured = colour == "checker"
    mat, tree = _material("Glow")
    em = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(em.outputs["Emission"], tree.nodes["Output"].inputs["Surface"])
    if colour != "constant":
        source = tree.nodes.new("ShaderNodeTexChecker" if textured else "ShaderNodeBlackbody")
        tree.links.new(source.outputs["Color"], em.inputs["Color"])
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(0, 0, 2))
    bpy.context.active_object.data.materials.append(mat)
    kinds = _export(scene, tmp_path).light_kinds
    assert "mesh" in kinds
    assert ("mesh_textured" in kinds) == textured


@pytest.mark.parametrize("lights", ["sun", "world", "sun+point", "sun+world", "sun+mesh"])
def test_single_emitter_kind_is_what_the_binary_does(scene, tmp_path, patched, lights):
    """`single_emitter` (what `light_tree_single_flat` acts on) is reported exactly where the
    binary then samples without the tree: there the render under the toggle is the tree-off
    render bit for bit; elsewhere it is the default render bit for bit."""
    if "sun" in lights:
        # Dim: its samples fall below the light threshold, which only the flat distribution
        # applies, so the tree's render differs from tree off's.
        _light("Sun", "SUN", (0, 0, 5), (0.3, 0.2, 0), energy=0.005, angle=math.radians(4))
    if "point" in lights:
        _light("Point", "POINT", (1, -1, 3), energy=100)
    if "world" in lights:
        tree = scene.world.node_tree
        noise = tree.nodes.new("ShaderNodeTexNoise")
        tree.links.new(noise.outputs["Color"], tree.nodes["Background"].inputs["Color"])
    bpy.ops.mesh.primitive_plane_add(size=4.0, location=(0, 0, 0))
    if "mesh" in lights:
        mat, tree = _material("Glow")
        em = tree.nodes.new("ShaderNodeEmission")
        tree.links.new(em.outputs["Emission"], tree.nodes["Output"].inputs["Surface"])
        bpy.ops.mesh.primitive_plane_add(size=0.5, location=(0, 0, 2))
        bpy.context.active_object.data.materials.append(mat)
    result = _export(scene, tmp_path)
    single = "single_emitter" in result.light_kinds
    assert single == (lights in ("sun", "world")), sorted(result.light_kinds)

    def render(name, variant, extra):
        job = runner.RenderJob(result.path, tmp_path / f"{name}.exr", 4, 1, variant,
                               binary=patched, extra_integrator=extra)
        return compare.read_rgb(runner.render(job).output)

    flat = render("flat", {"light_tree_single_flat": "true"}, {})
    other = (render("off", {}, {"use_light_tree": False}) if single else render("tree", {}, {}))
    assert flat.any(), "the render is black: the test scene is broken"
    assert compare.bit_identical(flat, other), f"max difference {abs(flat - other).max()}"
    if single:
        # The tree's render differs (it has no light threshold), so the check above can fail.
        assert not compare.bit_identical(flat, render("tree", {}, {}))


@pytest.mark.parametrize("space,ngon", [("TANGENT", False), ("OBJECT", False), ("TANGENT", True)])
def test_a_tangent_space_normal_map_gets_the_uv_maps_tangents(scene, tmp_path, space, ngon):
    """mikk_compute_tangents(): a tangent-space Normal Map makes the mesh carry its UV map's
    tangents and signs (per triangle corner, the reader's `tangent` and `tangent_sign`);
    another space needs none; a face of five corners (calc_tangents takes tris and quads) is
    a warning, never a silent flat normal."""
    verts = [(0, 0, 0), (1, 0, 0), (1.3, 0.8, 0), (0.5, 1.4, 0), (-0.3, 0.8, 0)]
    faces = [(0, 1, 2, 3, 4)] if ngon else [(0, 1, 2, 3), (0, 3, 4)]
    mesh = bpy.data.meshes.new("Mapped")
    mesh.from_pydata(verts, [], faces)
    mesh.uv_layers.new(name="UVMap")
    ob = bpy.data.objects.new("Mapped", mesh)
    scene.collection.objects.link(ob)
    mat, tree = _material("Bumpy")
    nmap, bsdf = tree.nodes.new("ShaderNodeNormalMap"), tree.nodes.new("ShaderNodeBsdfDiffuse")
    nmap.space = space
    tree.links.new(nmap.outputs["Normal"], bsdf.inputs["Normal"])
    tree.links.new(bsdf.outputs["BSDF"], tree.nodes["Output"].inputs["Surface"])
    mesh.materials.append(mat)
    result = _export(scene, tmp_path)
    (el,) = [m for m in ET.parse(result.path).getroot().iter("mesh")
             if len(m.get("P").split()) == 15]
    corners = 3 * sum(int(n) - 2 for n in el.get("nverts").split())
    if space == "TANGENT" and not ngon:
        assert len(el.get("tangent").split()) == 3 * corners
        signs = {float(s) for s in el.get("tangent_sign").split()}
        assert len(el.get("tangent_sign").split()) == corners and signs <= {-1.0, 1.0}
        assert not result.warnings
    else:
        assert el.get("tangent") is None and el.get("tangent_sign") is None
        assert [w for w in result.warnings if "tangents" in w] == (
            ["object 'Mapped': the tangents its normal map needs cannot be computed (it has "
             "faces of more than four corners); the normal is left unperturbed"] if ngon else [])
