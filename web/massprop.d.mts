// Types of massprop.mjs. Units: with a unit (given, or declared by a glTF or 3MF file)
// every figure is SI (m, kg, kg·m²); without one, mesh units and the density's mass.

export class MassPropError extends Error {
  /** With `perPart`, when the whole has no answer: each part's own (see Part). */
  parts?: Part[];
}
export class MeshError extends MassPropError {}
export class MeshFormatError extends MassPropError {}

/** Every option the module takes: the core's request schema, in JavaScript's spelling
 * (massprop::record::request::KEYS; tests/test_schema.py holds this interface to it). */
export interface Request {
  /** The mesh's length unit: "m", "cm", "mm", "um", "in", "ft"; with one, results are SI. */
  unit?: string;
  /** M/L³ (kg/m³ with a unit) or a material name ("steel", "PLA", ...); or one per part name. */
  density?: number | string | Record<string, number | string>;
  /** A material name, as density takes one (needs a unit). */
  material?: string;
  /** With a density per part: the density of the parts it does not name. */
  default?: number | string;
  /** The body's mass (the density follows; not with density), or one per part name. */
  mass?: number | Record<string, number>;
  /** Also each part on its own (the file's parts, else its solid bodies): `parts`. */
  perPart?: boolean;
  /** "solid" (default) or "shell" (mass on the surface). */
  mode?: "solid" | "shell";
  /** A shell's wall thickness, mesh units. */
  thickness?: number;
  /** A shell's mass per area. */
  arealDensity?: number;
  /** Check the surface first (default true). */
  check?: boolean;
  /** Close each hole by a fan of triangles before integrating. */
  closeHoles?: boolean;
  /** Use the convex hull of the vertices. */
  hull?: boolean;
  /** Vertices closer than this (mesh units) count as one for the checks. */
  weldTolerance?: number;
  /** Also certify the results (the `*_error_bound` fields). */
  errorBounds?: boolean;
  /** Also how far each result moves for the coordinates' precision: true (the file's
   * storage), "float32" / "float64" / "text", or an uncertainty in mesh units. */
  inputSensitivity?: boolean | number | string;
  /** The moments' order (moments() sets it). */
  order?: number;
  /** The moments' point (moments() sets it). */
  about?: "origin" | "centroid" | [number, number, number];
  /** Also fit the equivalent box and ellipsoid (equivalentBox() sets it). */
  primitives?: "density" | "mass";
}

export interface Options extends Omit<Request, "order" | "about" | "primitives"> {
  /** The file's extension ("stl", "obj", "ply", "off", "glb", "3mf", "dae") when the content does not tell. */
  format?: string;
  /** A file name for messages (its extension is used like `format`). */
  name?: string;
}

/** The surface check: the core's record (the Python package's CheckReport.to_dict). */
export interface CheckReport {
  vertices: number;
  faces: number;
  /** Vertices after welding exactly equal positions. */
  welded_vertices: number;
  watertight: boolean;
  consistently_oriented: boolean;
  closed: boolean;
  outward: boolean;
  manifold: boolean;
  boundary_edges: number;
  nonmanifold_edges: number;
  nonmanifold_vertices: number;
  inconsistent_edges: number;
  unbalanced_edges: number;
  odd_edges: number;
  degenerate_faces: number;
  components: number;
  unreferenced_vertices: number;
  /** Σ det / 6 about the local origin, mesh units³. */
  signed_volume: number;
  /** The gap the boundary's vertices are apart, when welding would close it. */
  weld_gap: number | null;
  suggested_weld_tolerance: number | null;
  ok: boolean;
  problems: string[];
  /** A few of each defect: edges as vertex index pairs, faces as indices. */
  boundary_edge_examples: [number, number][];
  nonmanifold_edge_examples: [number, number][];
  inconsistent_edge_examples: [number, number][];
  unbalanced_edge_examples: [number, number][];
  degenerate_face_examples: number[];
}

export type Vec3 = [number, number, number];
export type Mat3 = [Vec3, Vec3, Vec3];

export interface MassProperties {
  mode: "solid" | "shell";
  /** L³; null for a shell without a thickness. */
  volume: number | null;
  /** L². */
  area: number;
  mass: number;
  density: number;
  /** Mesh frame, L. */
  center_of_mass: Vec3;
  /** About the centre of mass, mesh axes, M·L²; off-diagonal = −∫xy dm. */
  inertia: Mat3;
  /** Ascending. */
  principal_moments: Vec3;
  /** The three axes (a right-handed frame), one per moment. */
  principal_axes: Mat3;
  radii_of_gyration: Vec3;
  repeated_moments: [boolean, boolean];
  positive_definite: boolean;
  triangle_inequality: boolean;
  /** "m" when the results are SI (a unit was given or declared), else null. */
  unit: string | null;
  /** The mesh's own length unit, when known. */
  input_unit: string | null;
  thickness: number | null;
  /** What the mesh's coordinates are multiplied by to give metres, with a unit. */
  metres_per_input_unit: number | null;
  /** The unit of each figure: length, area, volume, mass, density, inertia. */
  units: Record<"length" | "area" | "volume" | "mass" | "density" | "inertia", string>;
  /** The principal frame as URDF/SDF roll, pitch, yaw (rad, fixed axes x, y, z). */
  principal_rpy: Vec3;
  /** The principal frame as a unit quaternion (w, x, y, z), w ≥ 0 (MJCF's order). */
  principal_quat: [number, number, number, number];
  /** With errorBounds: bounds on |returned − exact| of each result, in its units; an
   * axis whose moment is not separated from another has none (null). */
  volume_error_bound?: number;
  mass_error_bound?: number;
  center_of_mass_error_bound?: Vec3;
  inertia_error_bound?: Mat3;
  principal_moments_error_bound?: Vec3;
  principal_axes_error_bound?: [number | null, number | null, number | null];
  /** "argument" or "file": where the unit came from. */
  unit_source: string | null;
  /** How each principal axis's sign was chosen. */
  sign_rule: [string, string, string];
  /** What was repaired: holes closed, faces added, area added, faces re-oriented,
   * components flipped, and the hull's [vertices, faces] when the hull was used. */
  repairs: {
    holes_closed: number;
    faces_added: number;
    area_added: number;
    faces_reoriented: number;
    components_flipped: number;
    hull: [number, number] | null;
  };
  /** These are the properties of the convex hull of the vertices. */
  hull: boolean;
  /** The conventions of the figures, as sentences. */
  conventions: Record<"units" | "inertia" | "principal", string>;
  check: CheckReport | null;
  warnings: string[];
  /** With `perPart`: each part on its own. */
  parts?: Part[];
}

/** One part of an assembly: its name in the file (or "body k"), and its own properties
 * (the MassProperties keys) or why it has none (`error`). */
export type Part = Partial<MassProperties> & {
  name: string;
  faces: number;
  closed: boolean;
  material: string | null;
  /** Lowest and highest corner of its bounding box, mesh frame, result units. */
  bounds: [Vec3, Vec3];
  /** The other parts whose volumes overlap this one's, by index in `parts`. */
  overlaps: number[];
  error?: string;
};

export function massProperties(bytes: Uint8Array | ArrayBuffer, options?: Options): MassProperties;
export function check(bytes: Uint8Array | ArrayBuffer, options?: Pick<Options, "format" | "name" | "weldTolerance">): CheckReport;

export interface Moments {
  order: number;
  /** The point the moments are about, mesh frame, L. */
  about: Vec3;
  /** [p, q, r, ∫ (x − P)^p (y − P)^q (z − P)^r dV] for every p + q + r ≤ order, graded
   * order (by degree, then p descending, then q descending); units L^(3+p+q+r). */
  moments: [number, number, number, number][];
  warnings: string[];
}

/**
 * The volume moments of order 0 to `order` (at most 40) about "origin", "centroid" or a
 * point (mesh frame, mesh units); options: the surface policies of massProperties.
 */
export function moments(
  bytes: Uint8Array | ArrayBuffer,
  order: number,
  about?: "origin" | "centroid" | Vec3,
  options?: Pick<Options, "format" | "name" | "check" | "closeHoles" | "hull" | "weldTolerance">,
): Moments;

export interface EquivalentPrimitive {
  shape: "box" | "ellipsoid";
  match: "density" | "mass";
  /** The body's centre of mass (the primitive's centre). */
  center: Vec3;
  /** The primitive's axes (the body's principal axes), one list each, det +1. */
  rotation: Mat3;
  mass: number;
  /** About the primitive's centre, mesh axes; off-diagonal = −∫xy dm. */
  inertia: Mat3;
}
export interface EquivalentBox extends EquivalentPrimitive {
  /** Full edge lengths along the axes, descending. */
  size: Vec3;
}
export interface EquivalentEllipsoid extends EquivalentPrimitive {
  semi_axes: Vec3;
}
/** "density" (default): the body's density, the mass follows; "mass": the body's mass. */
export type PrimitiveOptions = Options & { match?: "density" | "mass" };

/** The box with the body's principal moments, centred at its centre of mass. */
export function equivalentBox(bytes: Uint8Array | ArrayBuffer, options?: PrimitiveOptions): EquivalentBox;
/** The ellipsoid with the body's principal moments. */
export function equivalentEllipsoid(bytes: Uint8Array | ArrayBuffer, options?: PrimitiveOptions): EquivalentEllipsoid;

export interface RobotOptions {
  /** Write the whole one-link file, not only the inertial element. */
  full?: boolean;
  /** The mesh file the full file refers to, written as given. */
  meshFile?: string;
}

/** The URDF <inertial> (origin at the centre of mass; "principal" puts the principal
 * rotation in rpy), or with `full` a robot with one link; refuses an invalid tensor. */
export function toUrdf(p: MassProperties, options?: RobotOptions & { frame?: "mesh" | "principal"; link?: string }): string;
/** The SDFormat <inertial>, or with `full` an SDF 1.9 model with one link. */
export function toSdf(p: MassProperties, options?: RobotOptions & { frame?: "mesh" | "principal"; link?: string }): string;
/** The MJCF <inertial> (fullinertia, or with `principal` quat and diaginertia), or with
 * `full` a MuJoCo model with the mesh asset and one free body. */
export function toMjcf(p: MassProperties, options?: RobotOptions & { principal?: boolean; body?: string }): string;

/** One line of a {@link Table}: a labelled row of figures, or a line of text. */
export type TableLine =
  | { label: string; figures: string[]; plain: string[]; scale: string; unit: string }
  | { text: string };

/** A result as a person reads it (the command line's text, as HTML and as TSV). */
export interface Table {
  /** The length unit the figures use ("mm"; "L" in mesh units). */
  length: string;
  /** The mass unit ("g"; "M" in mesh units). */
  mass: string;
  lines: TableLine[];
  text: string;
  tsv: string;
  html: string;
}

/** A result in report units: a length (m, cm, mm, um, in, ft) and a mass (kg, g, lb),
 * as "mm,g"; by default the mesh's unit, and g below 1 kg, else kg. `digits`: each
 * figure to the place of its uncertainty; `ascii`: mm^3 rather than mm³. */
export function toTable(
  p: MassProperties | { parts: Part[] },
  options?: { reportUnits?: string | null; digits?: boolean; ascii?: boolean },
): Table;

/** The version of massprop this package is (its core's, as `massprop --version`). */
export const version: string;
