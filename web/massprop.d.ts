// Types of massprop.mjs. Units: with a unit (given, or declared by a glTF or 3MF file)
// every figure is SI (m, kg, kg·m²); without one, mesh units and the density's mass.

export class MassPropError extends Error {}
export class MeshError extends MassPropError {}
export class MeshFormatError extends MassPropError {}

export interface Options {
  /** The file's extension ("stl", "obj", "ply", "off", "glb", "3mf", "dae") when the content does not tell. */
  format?: string;
  /** A file name for messages (its extension is used like `format`). */
  name?: string;
  /** The mesh's length unit: "m", "cm", "mm", "um", "in", "ft". */
  unit?: string;
  /** M/L³ (kg/m³ with a unit), or a material name ("steel", "PLA", ...). */
  density?: number | string;
  /** A material name (needs a unit). */
  material?: string;
  /** The body's mass; the density follows. */
  mass?: number;
  /** "solid" (default) or "shell" (mass on the surface). */
  mode?: "solid" | "shell";
  /** A shell's wall thickness, mesh units. */
  thickness?: number;
  /** A shell's mass per area. */
  arealDensity?: number;
  /** Close each hole by a fan of triangles before integrating. */
  closeHoles?: boolean;
  /** Use the convex hull of the vertices. */
  hull?: boolean;
  /** Check the surface first (default true). */
  check?: boolean;
  /** Vertices closer than this (mesh units) count as one for the checks. */
  weldTolerance?: number;
  /** Also certify the results (error_bounds). */
  errorBounds?: boolean;
}

export interface CheckReport {
  vertices: number;
  faces: number;
  closed: boolean;
  watertight: boolean;
  consistently_oriented: boolean;
  outward: boolean;
  manifold: boolean;
  boundary_edges: number;
  nonmanifold_edges: number;
  inconsistent_edges: number;
  degenerate_faces: number;
  components: number;
  ok: boolean;
  problems: string[];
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
  error_bounds?: {
    volume: number;
    mass: number;
    center_of_mass: Vec3;
    inertia: Mat3;
    principal_moments: Vec3;
    principal_axes: [number | null, number | null, number | null];
  };
  check: CheckReport | null;
  warnings: string[];
}

export function massProperties(bytes: Uint8Array | ArrayBuffer, options?: Options): MassProperties;
export function check(bytes: Uint8Array | ArrayBuffer, options?: Pick<Options, "format" | "name" | "weldTolerance">): CheckReport;
