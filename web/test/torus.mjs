// A closed torus as a binary STL (the large file of the page test and the benchmark):
// n × m quads, 2nm triangles, outward, radii 30 and 10 (mm), centred at (5, -3, 2).
export function torusStl(n, m) {
  const faces = 2 * n * m;
  const buf = Buffer.alloc(84 + 50 * faces);
  buf.write("massprop test torus", 0, "ascii");
  buf.writeUInt32LE(faces, 80);
  const point = (i, j) => {
    const u = (2 * Math.PI * (i % n)) / n, v = (2 * Math.PI * (j % m)) / m;
    const r = 30 + 10 * Math.cos(v);
    return [5 + r * Math.cos(u), -3 + r * Math.sin(u), 2 + 10 * Math.sin(v)];
  };
  let at = 84;
  const tri = (a, b, c) => {
    at += 12; // normal left zero: readers recompute it
    for (const p of [a, b, c]) for (const x of p) { buf.writeFloatLE(x, at); at += 4; }
    at += 2;
  };
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < m; j++) {
      const a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      tri(a, b, c);
      tri(a, c, d);
    }
  }
  return buf;
}
