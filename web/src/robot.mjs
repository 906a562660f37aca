// Inertials for robot and simulation descriptions (URDF, SDFormat, MJCF), the same
// bytes as the Python package writes (python/massprop/_sim.py; node --test checks
// every data mesh against it). All three are SI and store the tensor about the centre
// of mass, in the axes of an inertial frame placed there, products of inertia as tensor
// entries: ixy = −∫ x y dm (docs/conventions.md).

import { MassPropError } from "./errors.mjs";

/**
 * A double as Python's `repr` writes it: the shortest text that reads back as the same
 * double, in fixed notation for exponents −4 to 15 and scientific otherwise; 0 (and
 * −0) is "0.0".
 */
export function pyRepr(x) {
  if (x === 0) return "0.0";
  if (Number.isNaN(x)) return "nan";
  if (!Number.isFinite(x)) return x > 0 ? "inf" : "-inf";
  const sign = x < 0 ? "-" : "";
  // toExponential() without digits is the shortest round-trip form, as repr's
  const [mantissa, exp] = Math.abs(x).toExponential().split("e");
  const digits = mantissa.replace(".", "");
  const e = Number(exp);
  if (e < -4 || e >= 16) {
    const frac = digits.length > 1 ? `${digits[0]}.${digits.slice(1)}` : digits;
    const pow = String(Math.abs(e)).padStart(2, "0");
    return `${sign}${frac}e${e < 0 ? "-" : "+"}${pow}`;
  }
  if (e < 0) return `${sign}0.${"0".repeat(-e - 1)}${digits}`;
  const whole = digits.slice(0, e + 1).padEnd(e + 1, "0");
  const rest = digits.slice(e + 1);
  return `${sign}${whole}.${rest || "0"}`;
}

const join = (xs) => Array.from(xs, pyRepr).join(" ");

/** An XML attribute value with its quotes, as Python's `xml.sax.saxutils.quoteattr`. */
export function quoteAttr(value) {
  let v = String(value).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
  v = v.replace(/\n/g, "&#10;").replace(/\r/g, "&#13;").replace(/\t/g, "&#9;");
  if (v.includes('"')) {
    return v.includes("'") ? `"${v.replace(/"/g, "&quot;")}"` : `'${v}'`;
  }
  return `"${v}"`;
}

/** Refuses a tensor simulators reject, saying why and what to do. */
function requireValid(p) {
  if (p.positive_definite && p.triangle_inequality) return;
  const broken = !p.positive_definite ? "is not positive definite" : "breaks the triangle inequality";
  throw new MassPropError(
    `refusing to write an inertia that ${broken} (principal moments ` +
      `${p.principal_moments.map(pyRepr).join(", ")}): simulators reject it. It usually ` +
      "comes from an open, self-intersecting or inside-out mesh; check the mesh " +
      "(check()), close its holes (closeHoles: true) or use hull: true",
  );
}

function unitNote(p) {
  if (p.unit) return "";
  return (
    "<!-- massprop: no length unit was given, so the mesh units are taken as metres " +
    "and the density as kg/m^3; pass --unit (unit=) if they are not -->\n"
  );
}

/** The tensor to write and the inertial frame's rpy. */
function frameOf(p, frame = "mesh") {
  if (frame === "mesh") return [p.inertia, [0, 0, 0]];
  if (frame === "principal") {
    const [a, b, c] = p.principal_moments;
    return [[[a, 0, 0], [0, b, 0], [0, 0, c]], p.principal_rpy];
  }
  throw new MassPropError(`frame must be 'mesh' or 'principal', got '${frame}'`);
}

function urdfElement(p, frame, indent) {
  const [i, rpy] = frameOf(p, frame);
  return (
    `${indent}<inertial>\n` +
    `${indent}  <origin xyz="${join(p.center_of_mass)}" rpy="${join(rpy)}"/>\n` +
    `${indent}  <mass value="${pyRepr(p.mass)}"/>\n` +
    `${indent}  <inertia ixx="${pyRepr(i[0][0])}" ixy="${pyRepr(i[0][1])}" ixz="${pyRepr(i[0][2])}" ` +
    `iyy="${pyRepr(i[1][1])}" iyz="${pyRepr(i[1][2])}" izz="${pyRepr(i[2][2])}"/>\n` +
    `${indent}</inertial>`
  );
}

function sdfElement(p, frame, indent) {
  const [i, rpy] = frameOf(p, frame);
  const rows = [["ixx", i[0][0]], ["ixy", i[0][1]], ["ixz", i[0][2]], ["iyy", i[1][1]], ["iyz", i[1][2]], ["izz", i[2][2]]];
  const body = rows.map(([k, v]) => `${indent}    <${k}>${pyRepr(v)}</${k}>`).join("\n");
  return (
    `${indent}<inertial>\n` +
    `${indent}  <pose>${join(p.center_of_mass)} ${join(rpy)}</pose>\n` +
    `${indent}  <mass>${pyRepr(p.mass)}</mass>\n` +
    `${indent}  <inertia>\n${body}\n${indent}  </inertia>\n` +
    `${indent}</inertial>`
  );
}

function mjcfElement(p, principal, indent) {
  if (principal) {
    const q = p.principal_quat;
    return (
      `${indent}<inertial pos="${join(p.center_of_mass)}" quat="${join(q)}" ` +
      `mass="${pyRepr(p.mass)}" diaginertia="${join(p.principal_moments)}"/>`
    );
  }
  const i = p.inertia;
  const full = join([i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]]);
  return `${indent}<inertial pos="${join(p.center_of_mass)}" mass="${pyRepr(p.mass)}" fullinertia="${full}"/>`;
}

function scale(p) {
  const s = p.metres_per_input_unit ?? 1;
  return join([s, s, s]);
}

function meshFileOf(options) {
  const file = options.meshFile;
  if (typeof file !== "string" || !file) throw new MassPropError("a full file needs the mesh's file name (meshFile)");
  return file;
}

/**
 * The URDF `<inertial>` of the link whose frame is the mesh frame (origin at the centre
 * of mass); `frame: "principal"` puts the principal rotation in rpy and the diagonal in
 * inertia. With `full` and `meshFile`, a robot with one link using the mesh as visual and
 * collision geometry (`link` names it).
 */
export function toUrdf(p, options = {}) {
  requireValid(p);
  const { frame = "mesh", full = false, link = "part" } = options;
  if (!full) return unitNote(p) + urdfElement(p, frame, "") + "\n";
  const mesh = `<mesh filename=${quoteAttr(meshFileOf(options))} scale="${scale(p)}"/>`;
  return (
    '<?xml version="1.0"?>\n' + unitNote(p) + `<robot name=${quoteAttr(link)}>\n` +
    `  <link name=${quoteAttr(link)}>\n` +
    `${urdfElement(p, frame, "    ")}\n` +
    `    <visual>\n      <geometry>\n        ${mesh}\n      </geometry>\n    </visual>\n` +
    `    <collision>\n      <geometry>\n        ${mesh}\n      </geometry>\n    </collision>\n` +
    "  </link>\n</robot>\n"
  );
}

/** The SDFormat `<inertial>` (pose and the six entries, as {@link toUrdf}); with `full`
 * and `meshFile` (written as given), an SDF 1.9 model with one link. */
export function toSdf(p, options = {}) {
  requireValid(p);
  const { frame = "mesh", full = false, link = "part" } = options;
  if (!full) return unitNote(p) + sdfElement(p, frame, "") + "\n";
  const mesh = `<mesh><uri>${meshFileOf(options)}</uri><scale>${scale(p)}</scale></mesh>`;
  return (
    '<?xml version="1.0"?>\n' + unitNote(p) + '<sdf version="1.9">\n' +
    `  <model name=${quoteAttr(link)}>\n` +
    `    <link name=${quoteAttr(link)}>\n` +
    `${sdfElement(p, frame, "      ")}\n` +
    `      <visual name="visual">\n        <geometry>${mesh}</geometry>\n      </visual>\n` +
    `      <collision name="collision">\n        <geometry>${mesh}</geometry>\n      </collision>\n` +
    "    </link>\n  </model>\n</sdf>\n"
  );
}

/** The MJCF `<inertial pos mass fullinertia="ixx iyy izz ixy ixz iyz">`, or with
 * `principal` the quat (w x y z) and diaginertia form; with `full` and `meshFile`
 * (written as given), a MuJoCo model with the mesh asset and one free body. */
export function toMjcf(p, options = {}) {
  requireValid(p);
  const { principal = false, full = false, body = "part" } = options;
  if (!full) return unitNote(p) + mjcfElement(p, principal, "") + "\n";
  const name = quoteAttr(body);
  return (
    unitNote(p) + `<mujoco model=${name}>\n` +
    `  <asset>\n    <mesh name=${name} file=${quoteAttr(meshFileOf(options))} scale="${scale(p)}"/>\n  </asset>\n` +
    "  <worldbody>\n" +
    `    <body name=${name}>\n` +
    "      <freejoint/>\n" +
    `${mjcfElement(p, principal, "      ")}\n` +
    `      <geom name="visual" type="mesh" mesh=${name} contype="0" conaffinity="0" group="1"/>\n` +
    `      <geom name="collision" type="mesh" mesh=${name} group="3"/>\n` +
    "    </body>\n  </worldbody>\n</mujoco>\n"
  );
}
