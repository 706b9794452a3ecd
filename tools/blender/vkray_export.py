"""vkray_export.py: export the open Blender scene to a vkray JSON scene.

Three ways to run it:
  * as an add-on: Edit > Preferences > Add-ons > Install from disk, pick this file; then
    File > Export > vkray scene (.json);
  * from Blender's command line:
        blender -b scene.blend --python tools/blender/vkray_export.py -- -o out/scene.json [--ply]
  * with Blender's Python module (`pip install bpy`):
        python3 tools/blender/vkray_export.py scene.blend -o out/scene.json [--ply]

What it writes (docs/blender.md has the whole mapping):
  * the scene camera: position, view and up vectors, focal length, sensor width and fit, resolution;
    an orthographic camera as its window (ortho_scale across the sensor fit's axis);
  * lights: point and spot (intensity = power / 4π), sun (irradiance = strength), area lights as
    emissive quads or disks (radiance = power / (π · area)), which the path tracer samples;
  * meshes, with modifiers applied, in object space with the object's matrix as their transform:
    inline, or with --ply as PLY files beside the JSON (written by Blender's own PLY exporter);
  * Principled BSDF materials: base colour, metallic, roughness (metallic_roughness for the path
    tracer; a Blinn-Phong exponent α = max(2, min(512, 2/r² − 2)) for the Whitted integrator),
    transmission as glass of the IOR, emission, and an image texture on the base colour;
  * the world colour as a constant background, and the render size and samples.
Blender is z-up and vkray y-up: a Blender point (x, y, z) is the vkray point (x, z, −y).
"""

bl_info = {
    "name": "vkray scene exporter",
    "author": "vkray",
    "version": (1, 0, 0),
    "blender": (4, 2, 0),
    "location": "File > Export > vkray scene (.json)",
    "description": "Export the scene to vkray's JSON scene format",
    "category": "Import-Export",
}

import json
import math
import os
import sys
import tempfile

import bpy
import mathutils

# Blender world (z up) to vkray world (y up): (x, y, z) -> (x, z, -y).
Z_UP_TO_Y_UP = mathutils.Matrix(((1, 0, 0, 0), (0, 0, 1, 0), (0, -1, 0, 0), (0, 0, 0, 1)))


def phong_exponent(roughness):
    """The Blinn-Phong exponent for a roughness r, as the issue fixes it: 2/r² − 2 in [2, 512]."""
    r = max(roughness, 1e-4)
    return max(2.0, min(512.0, 2.0 / (r * r) - 2.0))


def to_vkray_point(v):
    return [v.x, v.z, -v.y]


def rounded(values, digits=6):
    return [round(float(x), digits) for x in values]


def matrix_rows(m):
    return [rounded(row) for row in m]


class Exporter:
    """Builds the JSON document for one Blender scene; `warnings` collects what it could not map."""

    def __init__(self, scene, out_path, use_ply):
        self.scene = scene
        self.out_path = os.path.abspath(out_path)
        self.out_dir = os.path.dirname(self.out_path)
        self.use_ply = use_ply
        self.warnings = []
        self.materials = {}
        self.textures = {}
        self.meshes = {}
        self.shapes = []
        self.lights = []

    # ---- camera and render --------------------------------------------------------

    def camera(self):
        cam_obj = self.scene.camera
        if cam_obj is None:
            raise RuntimeError("the scene has no active camera")
        cam = cam_obj.data
        if cam.type not in ('PERSP', 'ORTHO'):
            self.warnings.append(f"camera {cam_obj.name}: only perspective and orthographic cameras "
                                 f"are exported; {cam.type} is written as perspective")
        if cam.shift_x != 0 or cam.shift_y != 0:
            self.warnings.append(f"camera {cam_obj.name}: lens shift is not supported and is ignored")
        m = Z_UP_TO_Y_UP @ cam_obj.matrix_world
        position = m.translation
        rot = m.to_3x3().normalized()
        direction = rot @ mathutils.Vector((0, 0, -1))
        up = rot @ mathutils.Vector((0, 1, 0))
        fit = cam.sensor_fit.lower()
        sensor = cam.sensor_height if fit == 'vertical' else cam.sensor_width
        r = self.scene.render
        width = max(1, round(r.resolution_x * r.resolution_percentage / 100))
        height = max(1, round(r.resolution_y * r.resolution_percentage / 100))
        out = {
            "position": rounded(position),
            "direction": rounded(direction),
            "up": rounded(up),
        }
        if cam.type == 'ORTHO':
            # ortho_scale spans the axis the sensor fit picks (auto: the larger one), the
            # other follows the image's aspect: a centred window in scene units
            horizontal = fit == 'horizontal' or (fit == 'auto' and width > height)
            half_w = half_h = cam.ortho_scale / 2
            if horizontal:
                half_h = half_w * height / width
            else:
                half_w = half_h * width / height
            out["projection"] = "orthographic"
            out["window"] = rounded((-half_w, half_w, -half_h, half_h))
        else:
            out["focal_length_mm"] = round(cam.lens, 6)
            out["sensor_width_mm"] = round(sensor, 6)
            out["sensor_fit"] = fit
        out["resolution"] = [width, height]
        if cam.dof.use_dof and cam.dof.aperture_fstop > 0:
            if cam.type == 'ORTHO':
                self.warnings.append(f"camera {cam_obj.name}: depth of field of an orthographic "
                                     f"camera is not exported (a pinhole is written)")
            else:
                # aperture radius = focal length / (2 N), in scene units (mm → m)
                out["aperture_radius"] = round(cam.lens / (2 * cam.dof.aperture_fstop) / 1000, 6)
                out["focus_distance"] = round(max(cam.dof.focus_distance, 1e-3), 6)
        return out

    def render(self):
        samples = 64
        if hasattr(self.scene, "cycles"):
            samples = int(self.scene.cycles.samples)
        return {"integrator": "path", "spp": max(1, min(samples, 4096)), "max_depth": 8}

    def background(self):
        world = self.scene.world
        if world is None:
            return [0, 0, 0]
        color, strength = world.color, 1.0
        if world.node_tree is not None:
            bg = next((n for n in world.node_tree.nodes if n.type == 'BACKGROUND'), None)
            if bg is not None:
                if bg.inputs["Color"].is_linked:
                    self.warnings.append("world: a linked background colour is exported as its default value")
                color = bg.inputs["Color"].default_value
                strength = bg.inputs["Strength"].default_value
        return rounded([color[0] * strength, color[1] * strength, color[2] * strength])

    # ---- materials ----------------------------------------------------------------

    def image_texture(self, node):
        image = node.image
        name = image.name
        if name in self.textures:
            return name
        path = bpy.path.abspath(image.filepath) if image.filepath else ""
        if image.packed_file is not None or not path or not os.path.exists(path):
            path = os.path.join(self.out_dir, bpy.path.clean_name(name) + ".png")
            saved = image.copy()
            saved.filepath_raw = path
            saved.file_format = 'PNG'
            saved.save()
            bpy.data.images.remove(saved)
        wrap = {"REPEAT": "repeat", "EXTEND": "clamp", "MIRROR": "mirror"}.get(node.extension, "repeat")
        self.textures[name] = {
            "type": "image",
            "file": os.path.relpath(path, self.out_dir),
            "wrap": wrap,
            "filter": "nearest" if node.interpolation == 'Closest' else "bilinear",
            "srgb": image.colorspace_settings.name.lower() in ("srgb", "srgb 2.2"),
        }
        return name

    def material(self, mat):
        if mat is None:
            return "default"
        if mat.name in self.materials:
            return mat.name
        out = {"diffuse": rounded(mat.diffuse_color[:3])}
        principled = None
        if mat.node_tree is not None:
            principled = next((n for n in mat.node_tree.nodes if n.type == 'BSDF_PRINCIPLED'), None)
        if principled is None:
            self.warnings.append(f"material {mat.name}: no Principled BSDF; exported as its viewport colour")
        else:
            out = self.principled(mat.name, principled)
        self.materials[mat.name] = out
        return mat.name

    def principled(self, name, node):
        def value(key):
            socket = node.inputs[key]
            if socket.is_linked and key != "Base Color":
                self.warnings.append(f"material {name}: {key} is linked; its default value is exported")
            return socket.default_value

        base = value("Base Color")
        metallic, roughness = float(value("Metallic")), float(value("Roughness"))
        transmission = float(value("Transmission Weight"))
        out = {}
        if transmission > 0.5:
            out.update({"type": "dielectric", "ior": round(float(value("IOR")), 6),
                        "diffuse": [0, 0, 0]})
            if roughness > 0.05:
                out.update({"bsdf": "rough_dielectric", "roughness": round(roughness, 6)})
        else:
            base_rgb = rounded(base[:3])
            # Whitted: Blinn-Phong lobe of the roughness; path: the glTF metallic-roughness BSDF
            specular = [round(0.04 * (1 - metallic) + c * metallic, 6) for c in base_rgb]
            out.update({
                "diffuse": base_rgb,
                "specular": specular,
                "shininess": round(phong_exponent(roughness), 4),
                "bsdf": "metallic_roughness",
                "metallic": round(metallic, 6),
                "roughness": round(roughness, 6),
            })
        link = node.inputs["Base Color"].links[0] if node.inputs["Base Color"].is_linked else None
        if link is not None:
            if link.from_node.type == 'TEX_IMAGE' and link.from_node.image is not None:
                out["diffuse_texture"] = self.image_texture(link.from_node)
            else:
                self.warnings.append(f"material {name}: Base Color from a {link.from_node.type} node is "
                                     "exported as its default value")
        emission = node.inputs["Emission Color"].default_value
        strength = float(node.inputs["Emission Strength"].default_value)
        if strength > 0 and max(emission[:3]) > 0:
            out["emission"] = rounded([c * strength for c in emission[:3]])
        return out

    # ---- geometry -----------------------------------------------------------------

    def mesh_data(self, obj, depsgraph):
        """The evaluated mesh of `obj` in object space: inline keys or a PLY file."""
        key = obj.data.name if not obj.modifiers else obj.name
        if key in self.meshes:
            return key
        if self.use_ply:
            self.meshes[key] = {"file": self.write_ply(obj, key)}
            return key
        evaluated = obj.evaluated_get(depsgraph)
        mesh = evaluated.to_mesh()
        mesh.calc_loop_triangles()
        uv_layer = mesh.uv_layers.active
        smooth = any(p.use_smooth for p in mesh.polygons)
        corner_normals = mesh.corner_normals if smooth else None
        index_of, vertices, normals, uvs, triangles = {}, [], [], [], []
        for tri in mesh.loop_triangles:
            face = []
            for loop in tri.loops:
                co = mesh.vertices[mesh.loops[loop].vertex_index].co
                n = tuple(corner_normals[loop].vector) if smooth else ()
                uv = tuple(uv_layer.data[loop].uv) if uv_layer else ()
                corner = (tuple(co), n, uv)
                if corner not in index_of:
                    index_of[corner] = len(vertices)
                    vertices.append(rounded(co))
                    if smooth:
                        normals.append(rounded(n))
                    if uv_layer:
                        uvs.append(rounded(uv))
                face.append(index_of[corner])
            triangles.append(face)
        evaluated.to_mesh_clear()
        data = {"vertices": vertices, "indices": triangles}
        if smooth:
            data["normals"] = normals
        if uv_layer:
            data["uvs"] = uvs
        self.meshes[key] = data
        return key

    def write_ply(self, obj, key):
        """Writes the object's evaluated mesh in object space with Blender's own PLY exporter."""
        name = bpy.path.clean_name(key) + ".ply"
        path = os.path.join(self.out_dir, name)
        saved_matrix = obj.matrix_world.copy()
        selection = [o for o in bpy.context.view_layer.objects if o.select_get()]
        try:
            for o in selection:
                o.select_set(False)
            obj.select_set(True)
            obj.matrix_world = mathutils.Matrix.Identity(4)
            bpy.context.view_layer.update()
            bpy.ops.wm.ply_export(filepath=path, export_selected_objects=True, apply_modifiers=True,
                                  export_triangulated_mesh=True, export_normals=True, export_uv=True,
                                  export_colors='NONE', forward_axis='Y', up_axis='Z', ascii_format=False)
        finally:
            obj.matrix_world = saved_matrix
            obj.select_set(False)
            for o in selection:
                o.select_set(True)
            bpy.context.view_layer.update()
        return name

    def mesh_object(self, obj, depsgraph):
        mesh_key = self.mesh_data(obj, depsgraph)
        slots = [s.material for s in obj.material_slots if s.material is not None]
        if len(slots) > 1:
            self.warnings.append(f"object {obj.name}: {len(slots)} materials; the first is used for all faces")
        shape = {"type": "mesh", "mesh": mesh_key, "material": self.material(slots[0] if slots else None),
                 "transform": [{"matrix": matrix_rows(Z_UP_TO_Y_UP @ obj.matrix_world)}]}
        self.shapes.append(shape)

    # ---- lights -------------------------------------------------------------------

    def light_object(self, obj):
        light = obj.data
        m = Z_UP_TO_Y_UP @ obj.matrix_world
        position = rounded(m.translation)
        rot = m.to_3x3()
        direction = (rot @ mathutils.Vector((0, 0, -1))).normalized()
        color = mathutils.Vector(light.color[:3])
        power = light.energy
        if light.type in ('POINT', 'SPOT'):
            # a point of power P radiates P / 4π per steradian; a spot is a point light cut to a cone
            entry = {"type": "point", "position": position,
                     "intensity": rounded(color * (power / (4 * math.pi)))}
            if light.type == 'SPOT':
                outer = math.degrees(light.spot_size) / 2
                entry.update({"type": "spot", "direction": rounded(direction),
                              "outer_angle": round(outer, 6),
                              "inner_angle": round(outer * (1 - light.spot_blend), 6)})
            self.lights.append(entry)
        elif light.type == 'SUN':
            self.lights.append({"type": "directional", "direction": rounded(direction),
                                "irradiance": rounded(color * power)})
        elif light.type == 'AREA':
            self.area_light(obj, light, m, color, power)

    def area_light(self, obj, light, m, color, power):
        """An area light as an emissive shape facing the light's −z, radiance P / (π A)."""
        sx = light.size
        sy = light.size if light.shape in ('SQUARE', 'DISK') else light.size_y
        if light.shape in ('DISK', 'ELLIPSE'):
            area = math.pi * sx * sy / 4
        else:
            area = sx * sy
        scale = m.to_scale()
        area *= abs(scale.x * scale.y)
        radiance = rounded(color * (power / (math.pi * max(area, 1e-12))))
        name = f"{obj.name} (area light)"
        self.materials[name] = {"diffuse": [0, 0, 0], "emission": radiance}
        matrix = [{"matrix": matrix_rows(m)}]
        if light.shape in ('DISK', 'ELLIPSE'):
            # vkray's disk lies in y = 0 facing +y: turn +y to Blender's −z and scale to the radii
            self.shapes.append({"type": "disk", "radius": 1, "material": name, "transform": [
                {"scale": [sx / 2, 1, sy / 2]}, {"rotate": {"axis": [1, 0, 0], "degrees": -90}}] + matrix})
        else:
            # the quad's normal edge_u × edge_v must point along the light's −z
            self.shapes.append({"type": "quad", "corner": [-sx / 2, sy / 2, 0], "edge_u": [sx, 0, 0],
                                "edge_v": [0, -sy, 0], "material": name, "transform": matrix})

    # ---- the document -------------------------------------------------------------

    def export(self):
        depsgraph = bpy.context.evaluated_depsgraph_get()
        camera = self.camera()
        for obj in self.scene.objects:
            if obj.hide_render:
                continue
            if obj.type == 'MESH':
                self.mesh_object(obj, depsgraph)
            elif obj.type == 'LIGHT':
                self.light_object(obj)
            elif obj.type not in ('CAMERA', 'EMPTY'):
                self.warnings.append(f"object {obj.name}: type {obj.type} is not exported")
        doc = {"format": "vkray-scene", "version": 1, "camera": camera, "background": self.background(),
               "ambient_light": [0, 0, 0]}
        if self.textures:
            doc["textures"] = self.textures
        if self.materials:
            doc["materials"] = self.materials
        if self.lights:
            doc["lights"] = self.lights
        if self.meshes:
            doc["meshes"] = self.meshes
        doc["shapes"] = self.shapes
        doc["render"] = self.render()
        return doc


def export_scene(path, use_ply=False, scene=None):
    """Writes the scene (default: the current one) to `path`; returns the warnings."""
    scene = scene or bpy.context.scene
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    exporter = Exporter(scene, path, use_ply)
    doc = exporter.export()
    # written under a temporary name and renamed, so the file is never half-written
    fd, tmp = tempfile.mkstemp(dir=exporter.out_dir, prefix=".vkray-export-", suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(tmp, exporter.out_path)
    for w in exporter.warnings:
        print(f"vkray_export: warning: {w}", file=sys.stderr)
    return exporter.warnings


# ---- the add-on ----------------------------------------------------------------------

try:
    from bpy_extras.io_utils import ExportHelper

    class VKRAY_OT_export(bpy.types.Operator, ExportHelper):
        """Export the scene to vkray's JSON scene format"""
        bl_idname = "export_scene.vkray"
        bl_label = "Export vkray scene"
        filename_ext = ".json"
        filter_glob: bpy.props.StringProperty(default="*.json", options={'HIDDEN'})
        use_ply: bpy.props.BoolProperty(name="Meshes as PLY files",
                                        description="Write meshes as PLY files beside the JSON",
                                        default=False)

        def execute(self, context):
            warnings = export_scene(self.filepath, self.use_ply, context.scene)
            for w in warnings:
                self.report({'WARNING'}, w)
            return {'FINISHED'}

    def menu_entry(self, context):
        self.layout.operator(VKRAY_OT_export.bl_idname, text="vkray scene (.json)")

    def register():
        bpy.utils.register_class(VKRAY_OT_export)
        bpy.types.TOPBAR_MT_file_export.append(menu_entry)

    def unregister():
        bpy.types.TOPBAR_MT_file_export.remove(menu_entry)
        bpy.utils.unregister_class(VKRAY_OT_export)
except (ImportError, AttributeError):  # bpy without its UI helpers
    pass


def main(argv):
    import argparse
    # Inside Blender the script's own arguments follow "--".
    inside_blender = bpy.app.binary_path != "" and "--" in sys.argv
    args = argv[argv.index("--") + 1:] if "--" in argv else argv[1:]
    parser = argparse.ArgumentParser(prog="vkray_export.py",
                                     description="Export a Blender scene to a vkray JSON scene.")
    if not inside_blender:
        parser.add_argument("blend", nargs="?", help="the .blend file to open (default: the open scene)")
    parser.add_argument("-o", "--output", required=True, help="the JSON file to write")
    parser.add_argument("--ply", action="store_true", help="write meshes as PLY files beside the JSON")
    opts = parser.parse_args(args)
    blend = getattr(opts, "blend", None)
    if blend:
        if not os.path.exists(blend):
            print(f"vkray_export: {blend}: no such file", file=sys.stderr)
            return 2
        bpy.ops.wm.open_mainfile(filepath=blend)
    try:
        export_scene(opts.output, opts.ply)
    except RuntimeError as e:
        print(f"vkray_export: {e}", file=sys.stderr)
        return 2
    print(f"vkray_export: wrote {opts.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
