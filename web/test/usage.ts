// Compiled (not run) by types.test.mjs: the README's uses of the package type-check
// against massprop.d.ts.
import {
  massProperties, check, moments, equivalentBox, equivalentEllipsoid, toUrdf, toSdf, toMjcf, toTable, version,
  MassPropError, MeshError, type MassProperties, type Table, type Vec3,
} from "../massprop.mjs";

declare const bytes: Uint8Array;
const p: MassProperties = massProperties(bytes, { format: "stl", unit: "mm", material: "pla", perPart: true });
const com: Vec3 = p.center_of_mass;
const mass: number = p.mass + com[0] + p.units.inertia.length;
const snippets: string[] = [toUrdf(p), toSdf(p, { frame: "principal" }), toMjcf(p, { principal: true, full: true, meshFile: "part.stl" })];
const size: Vec3 = equivalentBox(bytes, { unit: "mm", match: "mass" }).size;
const semi: Vec3 = equivalentEllipsoid(bytes).semi_axes;
const m4: number = moments(bytes, 4, "centroid").moments[0][3];
const closed: boolean = check(bytes, { name: "part.stl" }).closed;
const release: string = version;
try {
  massProperties(bytes);
} catch (e) {
  if (e instanceof MeshError) console.log(e.message, e.parts?.[0].name);
  else if (e instanceof MassPropError) console.log(e.message);
}
const table: Table = toTable(p, { reportUnits: "mm,g" });
const tsv: string = table.tsv + table.lines.map((l) => ("text" in l ? l.text : l.figures.join(" "))).join("\n");
console.log(mass, snippets, size, semi, m4, closed, p.parts?.map((q) => q.error ?? q.volume), tsv);
