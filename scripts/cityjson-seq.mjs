// A CityJSON file as CityJSONSeq (the conversion crates/cli/tests/cityjson.rs makes in
// Rust): the metadata line with the `transform`, then one CityJSONFeature per top-level
// city object with its children, vertices renumbered per feature (texture and material
// references dropped: a feature here carries no appearance). `--repeat N` writes every
// feature N times with the ids made unique: a longer stream for the streaming benchmark
// (docs/BENCHMARKS.md, "CityJSON").
//
//   node scripts/cityjson-seq.mjs IN.city.json OUT.city.jsonl [--repeat N]
import { readFileSync, writeFileSync } from 'node:fs';

const [input, output, ...rest] = process.argv.slice(2);
const k = rest.indexOf('--repeat');
const repeat = k >= 0 ? Number(rest[k + 1]) : 1;
if (!input || !output || !Number.isInteger(repeat) || repeat < 1) {
  console.error('usage: node scripts/cityjson-seq.mjs IN.city.json OUT.city.jsonl [--repeat N]');
  process.exit(2);
}
const doc = JSON.parse(readFileSync(input, 'utf8'));
const header = { type: 'CityJSON', version: doc.version, transform: doc.transform, CityObjects: {}, vertices: [] };
const lines = [JSON.stringify(header)];
const objects = doc.CityObjects ?? {};
const renumber = (v, map) => {
  if (Array.isArray(v)) return v.map((x) => renumber(x, map));
  if (!map.has(v)) map.set(v, map.size);
  return map.get(v);
};
for (let r = 0; r < repeat; r++) {
  const rename = (id) => (repeat > 1 ? `r${r}-${id}` : id);
  for (const [id, o] of Object.entries(objects)) {
    if (o.parents) continue;
    const ids = [id, ...(o.children ?? [])];
    const map = new Map();
    const cityObjects = {};
    for (const c of ids) {
      const obj = structuredClone(objects[c]);
      for (const g of obj.geometry ?? []) {
        g.boundaries = renumber(g.boundaries, map);
        delete g.texture;
        delete g.material;
      }
      if (obj.parents) obj.parents = obj.parents.map(rename);
      if (obj.children) obj.children = obj.children.map(rename);
      cityObjects[rename(c)] = obj;
    }
    const vertices = [...map.keys()].map((old) => doc.vertices[old]);
    lines.push(JSON.stringify({ type: 'CityJSONFeature', id: rename(id), CityObjects: cityObjects, vertices }));
  }
}
writeFileSync(output, lines.join('\n') + '\n');
console.log(`${output}: ${lines.length - 1} features`);
