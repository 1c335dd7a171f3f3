// npm audit of what ships: the packages the site bundles (BUNDLED, and what they depend on),
// not the dev tools. They are devDependencies, as the site is built and never installed, and
// so that the math library `npm pack` makes (curves-lab/math) brings a math user no dependency;
// `npm audit --omit=dev` would then audit nothing, so this script picks them out of the whole
// tree's report. It fails on any known vulnerability in them, and when src/ imports a package
// not listed in BUNDLED. Where the registry's advisory service cannot be reached (a mirror
// without it answers 405), it says so and passes, unless CURVES_LAB_AUDIT_STRICT=1.
import { spawnSync } from 'node:child_process';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { packageSpecifiers } from './package-specifiers.mjs';

/** The packages src/ imports, which Vite bundles into the site (qr: the print view's QR codes). */
const BUNDLED = ['katex', 'qr'];

/** The packages the sources under dir import (bare specifiers, `node:` aside). */
function importedPackages(dir, found = new Set()) {
  for (const name of readdirSync(dir)) {
    const file = path.join(dir, name);
    if (statSync(file).isDirectory()) importedPackages(file, found);
    else if (/\.(ts|mts|js|mjs)$/.test(name)) {
      for (const spec of packageSpecifiers(readFileSync(file, 'utf8'))) {
        found.add(
          spec
            .split('/')
            .slice(0, spec.startsWith('@') ? 2 : 1)
            .join('/'),
        );
      }
    }
  }
  return found;
}

const unlisted = [...importedPackages('src')].filter((name) => !BUNDLED.includes(name));
if (unlisted.length > 0) {
  console.error(
    `audit: src/ imports ${unlisted.join(', ')}: add it to BUNDLED in scripts/audit.mjs.`,
  );
  process.exit(1);
}

/** BUNDLED and everything they depend on, by package-lock.json (nested copies first). */
function shipped() {
  const { packages } = JSON.parse(readFileSync('package-lock.json', 'utf8'));
  const names = new Set();
  const visit = (name, from) => {
    for (let dir = from; ; dir = dir.replace(/\/?node_modules\/[^/]+(\/[^/]+)?$/, '')) {
      const key = `${dir ? `${dir}/` : ''}node_modules/${name}`;
      const entry = packages[key];
      if (entry) {
        if (names.has(name)) return;
        names.add(name);
        for (const dep of Object.keys(entry.dependencies ?? {})) visit(dep, key);
        return;
      }
      if (!dir) return;
    }
  };
  for (const name of BUNDLED) visit(name, '');
  return names;
}

const ships = shipped();
const run = spawnSync('npm', ['audit', '--json'], { encoding: 'utf8' });
let report;
try {
  report = JSON.parse(run.stdout);
} catch {
  report = { error: { summary: run.stderr.trim() || 'no report' } };
}
// A failed request comes back as { error } or as the HTTP error itself ({ statusCode, message }).
if (report.error || report.statusCode) {
  const why = report.message || report.error?.summary || 'unknown error';
  console.log(`audit: the advisory service gave no report (${String(why).split('\n')[0]}).`);
  process.exit(process.env.CURVES_LAB_AUDIT_STRICT === '1' ? 1 : 0);
}
const found = Object.values(report.vulnerabilities ?? {}).filter((v) => ships.has(v.name));
if (found.length > 0) {
  for (const v of found) {
    const via = v.via.map((x) => (typeof x === 'string' ? x : `${x.title} (${x.url})`));
    console.error(`audit: ${v.name} ${v.range}, ${v.severity}: ${via.join('; ')}`);
  }
  console.error(`audit: ${found.length} vulnerable packages in what ships.`);
  process.exit(1);
}
console.log(
  `audit: 0 known vulnerabilities in the ${ships.size} packages that ship (${[...ships].join(', ')}).`,
);
