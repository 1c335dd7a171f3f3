/**
 * URL fuzz cases for every scene's parameters, shared by the Node property test
 * (tests/ui/urlFuzz.test.ts, fast-check runs) and the browser test (e2e/url-fuzz.spec.ts,
 * the same arbitraries sampled with a fixed seed).
 *
 * A group is one scene, a set of valid parts, and several variants that add bad parts (or
 * repeat a key). What a variant must do: refuse each bad part with a message quoting it, and
 * reach exactly the state of the valid parts alone — the fallback touches that part only.
 */
import fc from 'fast-check';
import { BASIS_IDS } from '../src/math';
import { parseBernsteinParams } from '../src/ui/scenes/bernstein/state';
import { parseBezierDisplay, parseBezierParams } from '../src/ui/scenes/bezier/options';
import { parseBlendingParams } from '../src/ui/scenes/blending/state';
import { derive } from '../src/ui/scenes/constraints/state';
import { parseConstraintsParams } from '../src/ui/scenes/constraints/urlParams';
import { parseChainParams } from '../src/ui/scenes/continuity/chainUrl';
import { parseCubicParams } from '../src/ui/scenes/cubic/state';
import { parseRepresentationsParams } from '../src/ui/scenes/representations/circle';
import { parseSplineParams } from '../src/ui/scenes/spline/ducks';
import { parseLabParams } from '../src/ui/scenes/lab/labUrl';
import { SET_IDS, practiceSet, readPracticeLocation } from '../src/practice';
import { KIND_IDS } from '../src/practice/types';
import type { Parsed } from '../src/ui/kit/urlState';
import { parseCurveParams } from '../src/ui/kit/urlState';
import { parseCurveScene } from '../src/ui/parts/curveScene';

/** A key and its value as it stands in the query string (already percent-encoded). */
export type Pair = readonly [key: string, encoded: string];

export interface FuzzVariant {
  /** The bad parts, in order; a key may repeat a valid one (then it comes after it). */
  readonly bad: readonly Pair[];
  /** The keys whose (first) value is refused: each must be named in a message. */
  readonly refused: readonly string[];
  /** Keys that appear more than once in the whole query. */
  readonly repeated: readonly string[];
}

export interface FuzzGroup {
  readonly scene: string;
  readonly valid: readonly Pair[];
  readonly variants: readonly FuzzVariant[];
}

/** What the browser's `window.__pwned` trap is set to by every script payload. */
export const PWNED = '__pwned';

/** Markup and script that must never run or enter the DOM as elements. */
export const PAYLOADS: readonly string[] = [
  `<script>window.${PWNED}=1</script>`,
  `"><img src=x onerror="window.${PWNED}=1">`,
  `'><svg onload=window.${PWNED}=1>`,
  `javascript:window.${PWNED}=1`,
  `</p><iframe src="javascript:window.${PWNED}=1"></iframe>`,
  `\\href{javascript:window.${PWNED}=1}{x}`,
  `\\htmlId{x}{y}\\url{javascript:alert(1)}`,
  `{{constructor.constructor('window.${PWNED}=1')()}}`,
  `\${window.${PWNED}=1}`,
  `<math><mtext><img src=x onerror=window.${PWNED}=1></mtext></math>`,
];

/** Numbers and near-numbers that every numeric part must refuse. */
const BAD_NUMBERS: readonly string[] = [
  'NaN',
  'Infinity',
  '-Infinity',
  '1e308',
  '-1e308',
  '1e999',
  '',
  ' ',
  '--3',
  '0x10',
  '1,5e',
  'null',
  'undefined',
  '[object Object]',
];

const enc = encodeURIComponent;

// ---- valid parts -------------------------------------------------------------------------

/** A world coordinate as a link would carry it: integers and decimals up to ±1,000,000. */
const coordinate = fc.oneof(
  fc.integer({ min: -20, max: 20 }).map(String),
  fc.integer({ min: -20_000, max: 20_000 }).map((k) => String(k / 1000)),
  fc.constantFrom('0', '-0', '1000000', '-1000000', '0.000001', '1e3', '2.5E-3'),
);
const point = fc.tuple(coordinate, coordinate).map(([x, y]) => `${x},${y}`);
const points = (n: number): fc.Arbitrary<string> =>
  fc.array(point, { minLength: n, maxLength: n }).map((p) => p.join(';'));
const point3 = fc.tuple(coordinate, coordinate, coordinate).map((p) => p.join(','));
const points3 = (n: number): fc.Arbitrary<string> =>
  fc.array(point3, { minLength: n, maxLength: n }).map((p) => p.join(';'));
const unit = fc.integer({ min: 0, max: 1000 }).map((k) => String(k / 1000));
const flag = fc.constantFrom('0', '1');

const constraintToken = fc.constantFrom(
  'v0',
  'v1',
  'v1/3',
  'v2/3',
  'v1/2',
  'v0.25',
  'd0',
  'd1',
  'd1/2',
  'dd0',
  'dd1',
  'slide',
  "Q'(0)",
  'Q(1)',
);

/** The valid parts a scene reads, each on its own (their values never depend on each other). */
type ValidParts = fc.Arbitrary<Readonly<Record<string, string>>>;

const curveParts = (withBasis: boolean): ValidParts =>
  fc.record(
    {
      ...(withBasis ? { basis: fc.constantFrom(...BASIS_IDS) } : {}),
      g: points(4),
      t: unit,
    },
    { requiredKeys: [] },
  );

const VALID: Readonly<Record<string, ValidParts>> = {
  lab: curveParts(true),
  hermite: curveParts(false),
  blending: curveParts(true),
  bezier: fc
    .tuple(
      curveParts(true),
      fc.record(
        {
          hull: flag,
          casteljau: flag,
          velocity: flag,
          tangents: fc.constantFrom('full', 'third'),
        },
        { requiredKeys: [] },
      ),
    )
    .map(([a, b]) => ({ ...a, ...b }))
    // G in another basis is shown as Bezier points with a note (the scene's, not a refusal):
    // keep the groups whose valid parts are silent, as for continuity below.
    .filter((parts) => parseBezierParams(new URLSearchParams(parts)).messages.length === 0),
  spline: fc
    .record(
      {
        p: fc.integer({ min: 2, max: 30 }).chain(points),
        // At most 6: the default bench's count, so the duck stays valid if p is refused.
        duck: fc.integer({ min: 1, max: 6 }),
        comb: flag,
      },
      { requiredKeys: [] },
    )
    .map(({ duck, ...rest }) => {
      const n = rest.p === undefined ? 6 : rest.p.split(';').length;
      return duck === undefined ? rest : { ...rest, duck: String(Math.min(duck, n)) };
    }),
  representations: fc.record(
    {
      c: fc.integer({ min: -5000, max: 5000 }).map((k) => String(k / 1000)),
      u: fc.integer({ min: 0, max: 6283 }).map((k) => String(k / 1000)),
      probe: point,
    },
    { requiredKeys: [] },
  ),
  cubic: fc.record({ C: points(4), t: unit }, { requiredKeys: [] }),
  constraints: fc
    .record(
      {
        c: fc.array(constraintToken, { minLength: 4, maxLength: 4 }).map((t) => t.join(',')),
        g: points(4),
        step: fc.integer({ min: 0, max: 8 }),
      },
      { requiredKeys: [] },
    )
    .map(({ step, ...rest }) => {
      if (step === undefined) return rest;
      // A step this inversion has (the Hermite one when c is absent, as when it is refused).
      const steps = derive(parseConstraintsParams(new URLSearchParams(rest)).value).result.steps;
      const most = steps.length;
      return { ...rest, step: String(Math.min(step, most)) };
    }),
  continuity: fc
    .record(
      {
        basis: fc.constantFrom('bezier', 'hermite'),
        level: fc.constantFrom('none', 'C0', 'G1', 'C1', 'G2', 'C2', 'g1', ' c2 '),
        g: fc
          .integer({ min: 2, max: 5 })
          .chain((n) =>
            fc.array(points(4), { minLength: n, maxLength: n }).map((s) => s.join('|')),
          ),
        // At most 2: within the default chain (3 segments) and any given one.
        t: fc.integer({ min: 0, max: 2000 }).map((k) => String(k / 1000)),
      },
      { requiredKeys: [] },
    )
    .filter((parts) => {
      // A level the chain cannot hold within the map falls back with its own message:
      // valid, but not "nothing to say". Keep the groups whose valid parts are silent.
      const params = new URLSearchParams(parts as Record<string, string>);
      return parseChainParams(params).messages.length === 0;
    }),
  bernstein: fc
    .record(
      {
        n: fc.integer({ min: 1, max: 16 }),
        t: unit,
        i: fc.integer({ min: 0, max: 4 }),
        stack: flag,
      },
      { requiredKeys: [] },
    )
    .map(({ n, i, ...rest }) => ({
      ...rest,
      ...(n === undefined ? {} : { n: String(n) }),
      // Within the default degree (4) and the given one, so it is valid either way.
      ...(i === undefined ? {} : { i: String(Math.min(i, n ?? 4)) }),
    })),
  summary: fc.constant({}),
  // The lab in space (`dim=3`, always among its valid parts): G's rows in three coordinates.
  lab3: fc
    .tuple(
      fc.constant({ dim: '3' }),
      fc.record(
        {
          basis: fc.constantFrom(...BASIS_IDS),
          g: points3(4),
          t: unit,
        },
        { requiredKeys: [] },
      ),
    )
    .map(([a, b]) => ({ ...a, ...b })),
  // One exercise (kind, seed), or an item of a set (set, seed and always its item: without an
  // item a set opens at its first, and a bad item would then leave nothing to fall back to).
  practice: fc.oneof(
    fc.record(
      {
        kind: fc.constantFrom(...KIND_IDS),
        seed: fc.integer({ min: 0, max: 2 ** 32 - 1 }).map(String),
      },
      { requiredKeys: [] },
    ),
    fc
      .record({
        set: fc.constantFrom(...SET_IDS),
        seed: fc.option(fc.integer({ min: 0, max: 99_999 }), { nil: undefined }),
        item: fc.integer({ min: 1, max: 40 }),
      })
      .map(({ set, seed, item }) => {
        const count = practiceSet(set, seed ?? 1).items.length;
        const parts = { set, item: String(Math.min(item, count)) };
        return seed === undefined ? parts : { ...parts, seed: String(seed) };
      }),
  ),
};

/** The scene a group opens: its id, but for the lab's 3D cases. */
export const sceneOf = (group: string): string => (group === 'lab3' ? 'lab' : group);

export const FUZZED_SCENES = Object.keys(VALID);

/** The keys each scene reads (bad values for them must be refused). */
export const SCENE_KEYS: Readonly<Record<string, readonly string[]>> = {
  lab: ['basis', 'g', 't', 'dim'],
  hermite: ['g', 't'],
  blending: ['basis', 'g', 't'],
  bezier: ['basis', 'g', 't', 'hull', 'casteljau', 'velocity', 'tangents'],
  spline: ['p', 'duck', 'comb'],
  representations: ['c', 'u', 'probe'],
  cubic: ['C', 't'],
  constraints: ['c', 'g', 'step'],
  continuity: ['basis', 'level', 'g', 't'],
  bernstein: ['n', 't', 'i', 'stack'],
  summary: [],
  lab3: ['basis', 'g', 't', 'dim'],
  practice: ['kind', 'seed', 'set', 'item'],
};

// ---- the scenes' parsers, as one state and its messages ----------------------------------

/** The state a scene reads from a query, and what it says about it (the app adds no more). */
/** Each scene's own parser (the one its definition names), one shape for all. */
export const SCENE_PARSERS: Readonly<Record<string, (params: URLSearchParams) => Parsed<unknown>>> =
  {
    lab: parseLabParams,
    // The lab's 3D cases: a key read alone is read in space.
    lab3: (params) => {
      const own = new URLSearchParams(params);
      if (!own.has('dim')) own.set('dim', '3');
      return parseLabParams(own);
    },
    practice: (params) => {
      const { location, messages } = readPracticeLocation(params);
      return { value: location, messages };
    },
    hermite: (params) => parseCurveScene('hermite', params),
    bezier: parseBezierParams,
    blending: parseBlendingParams,
    spline: parseSplineParams,
    representations: parseRepresentationsParams,
    cubic: parseCubicParams,
    constraints: parseConstraintsParams,
    continuity: parseChainParams,
    bernstein: parseBernsteinParams,
  };

/** What the fuzz compares: the scenes' parsers, where two show more than the URL set. */
const PARSERS: Readonly<Record<string, (params: URLSearchParams) => Parsed<unknown>>> = {
  ...SCENE_PARSERS,
  // The scene's messages, and the curve as read: the scene shows it in both bases, where a
  // converted G may leave the map (the scene's drawing, not what the URL set).
  blending: (params) => ({
    value: parseCurveParams(params).value,
    messages: parseBlendingParams(params).messages,
  }),
  // The curve as read, not converted to Bezier points: the conversion's note is no refusal.
  bezier: (params) => {
    const curve = parseCurveParams(params);
    const display = parseBezierDisplay(params);
    return {
      value: [curve.value, display.value],
      messages: [...curve.messages, ...display.messages],
    };
  },
};

export function parseScene(
  scene: string,
  params: URLSearchParams,
): { state: unknown; messages: readonly string[] } {
  const parse = PARSERS[scene];
  if (!parse) return { state: undefined, messages: [] };
  const { value, messages } = parse(params);
  return { state: value, messages };
}

/** True when the scene refuses `key=<encoded>` on its own (it says something about it). */
export function refuses(scene: string, key: string, encoded: string): boolean {
  return parseScene(scene, new URLSearchParams(`${key}=${encoded}`)).messages.length > 0;
}

// ---- bad parts ---------------------------------------------------------------------------

/** Bytes as %XX: often not UTF-8 at all, which URLSearchParams turns into U+FFFD. */
const randomBytes = fc
  .uint8Array({ minLength: 1, maxLength: 40 })
  .map((bytes) =>
    Array.from(bytes, (b) => `%${b.toString(16).padStart(2, '0').toUpperCase()}`).join(''),
  );

/** Raw text, encoded as a link would be. */
const randomText = fc.string({ unit: 'binary', maxLength: 60 }).map(enc);

/** Broken escapes the decoder must survive: `%`, `%zz`, half a UTF-8 sequence. */
const brokenEscapes = fc.constantFrom('%', '%zz', '%E0%A4', '%C3', '%ED%A0%80', '%00', '%%41');

/** A value of the right shape with the wrong number of points, rows or segments. */
function wrongCount(key: string): fc.Arbitrary<string> {
  switch (key) {
    case 'g':
    case 'C':
      return fc
        .oneof(fc.integer({ min: 1, max: 3 }), fc.integer({ min: 5, max: 9 }))
        .chain(points)
        .map(enc);
    case 'p':
      return fc.constantFrom('1,2', `${'0,0;'.repeat(1000)}1,1`).map(enc);
    case 'probe':
      return fc.constantFrom('1', '1,2,3', ',', '1;2').map(enc);
    case 'dim':
      return fc.constantFrom('1', '4', '2.5', '3d', ' 3', '03', '-3', 'three', '2,3').map(enc);
    case 'seed':
      return fc.constantFrom('-1', '1.5', '4294967296', '99999999999', '1e3', '0x10').map(enc);
    case 'item':
      return fc.constantFrom('0', '-1', '999', '1.5', 'first').map(enc);
    case 'kind':
    case 'set':
      return fc.constantFrom('Hermite', 'power_basis', 'bezier', 'all', 'review2').map(enc);
    default:
      return fc.constant(enc('1,2;3,4'));
  }
}

/** Four rows in space with one z missing, empty or not a number (dim=3's own ways to be wrong). */
const spaceRowsSpoiled = fc
  .tuple(
    points3(4),
    fc.integer({ min: 0, max: 3 }),
    fc.constantFrom('', 'NaN', 'Infinity', 'z', '1e999', '1,'),
  )
  .map(([rows, i, z]) => {
    const list = rows.split(';');
    const [x, y] = list[i]!.split(',');
    list[i] = z === '' && i % 2 === 1 ? `${x},${y}` : `${x},${y},${z}`;
    // A missing z in one row only: the others keep theirs (not the plane's four x,y rows).
    return enc(list.join(';'));
  });

/** The usual suspects: the bad numbers, the payloads, 10,000 characters. */
const classic = fc.oneof(
  fc.constantFrom(...BAD_NUMBERS).map(enc),
  fc.constantFrom(...PAYLOADS).map(enc),
  fc.constantFrom('x', '9', '<', '0,').map((c) => enc(c.repeat(10_000 / c.length))),
);

/** Payloads glued onto an otherwise valid part: the whole part must go. */
function spoiled(valid: string): fc.Arbitrary<string> {
  return fc.constantFrom(...PAYLOADS).map((p) => enc(`${decodeURIComponent(valid)}${p}`));
}

function badValue(scene: string, key: string, valid: string | undefined): fc.Arbitrary<string> {
  const shaped = fc.oneof(
    { weight: 3, arbitrary: classic },
    { weight: 2, arbitrary: randomBytes },
    { weight: 2, arbitrary: randomText },
    { weight: 1, arbitrary: brokenEscapes },
    { weight: 2, arbitrary: wrongCount(key) },
    { weight: 1, arbitrary: spoiled(valid ?? '0') },
    {
      weight: 1,
      // Encoded as a link carries them: a raw trailing space would be cut from the address.
      arbitrary: fc.constantFrom('bezierx', 'Bezier ', 'catmull_rom', 'B-Spline').map(enc),
    },
    { weight: key === 'g' ? 2 : 0, arbitrary: spaceRowsSpoiled },
  );
  // Random text may happen to be valid ("1" for t): such a draw is no bad part.
  return shaped.filter((v) => refuses(scene, key, v));
}

/** One variant: 1 to 3 bad parts, or a repeated key with a bad second (or first) value. */
function variant(
  scene: string,
  valid: Readonly<Record<string, string>>,
): fc.Arbitrary<FuzzVariant> {
  const keys = SCENE_KEYS[scene] ?? [];
  if (keys.length === 0) {
    // A scene with no parameters ignores every key silently: only the payloads matter here.
    return fc
      .constantFrom(...PAYLOADS)
      .map((p) => ({ bad: [['t', enc(p)] as Pair], refused: [], repeated: [] }));
  }
  const free = keys.filter((k) => valid[k] === undefined);
  const bad = fc
    .uniqueArray(fc.constantFrom(...keys), { minLength: 1, maxLength: Math.min(3, keys.length) })
    .chain((chosen) =>
      fc.tuple(...chosen.map((k) => badValue(scene, k, valid[k]).map((v): Pair => [k, v]))),
    )
    .map((pairs): FuzzVariant => {
      // A bad value for a key the valid parts already hold is a repeat: the first one wins.
      const repeated = pairs.filter(([k]) => valid[k] !== undefined).map(([k]) => k);
      const refused = pairs.filter(([k]) => valid[k] === undefined).map(([k]) => k);
      return { bad: pairs, refused, repeated };
    });
  const variants: fc.Arbitrary<FuzzVariant>[] = [bad];
  if (free.length > 0) {
    // The same key twice, the bad value first: it is refused, and the good second one ignored.
    variants.push(
      fc.constantFrom(...free).chain((k) =>
        fc.tuple(badValue(scene, k, undefined), unitOrFlag(k)).map(([v, second]): FuzzVariant => ({
          bad: [
            [k, v],
            [k, second],
          ],
          refused: [k],
          repeated: [k],
        })),
      ),
    );
  }
  return fc.oneof(...variants);
}

/** A second value for a repeated key (valid or not, it is ignored: the first one is read). */
const unitOrFlag = (key: string): fc.Arbitrary<string> =>
  key === 'g' ? points(4).map(enc) : fc.constantFrom('0', '1', '0.5');

export function groupArbitrary(variantsPerGroup = 5): fc.Arbitrary<FuzzGroup> {
  return fc.constantFrom(...FUZZED_SCENES).chain((scene) =>
    VALID[scene]!.chain((valid) =>
      fc
        .array(variant(scene, valid), { minLength: variantsPerGroup, maxLength: variantsPerGroup })
        .map((variants): FuzzGroup => ({
          scene,
          valid: Object.entries(valid).map(([k, v]): Pair => [k, enc(v)]),
          variants,
        })),
    ),
  );
}

/** Scene ids that are no scene: shown as the contents, with a message. */
export const UNKNOWN_SCENES = fc.oneof(
  fc.constantFrom('labx', 'LAB', 'Lab ', 'scene', '0', 'constructor', '__proto__', 'toString'),
  fc.constantFrom(...PAYLOADS).map(enc),
  randomBytes,
  randomText.filter((s) => !FUZZED_SCENES.includes(decodeURIComponent(s)) && s !== ''),
);

/** The query of the valid parts alone, and with a variant's bad parts. */
export function queries(group: FuzzGroup, v: FuzzVariant): { valid: string; withBad: string } {
  const join = (pairs: readonly Pair[]) => pairs.map(([k, val]) => `${k}=${val}`).join('&');
  const scene = `scene=${sceneOf(group.scene)}`;
  const valid = [scene, join(group.valid)].filter(Boolean).join('&');
  return { valid, withBad: [valid, join(v.bad)].filter(Boolean).join('&') };
}

/** Deterministic groups for the browser test: the same every run, for a given seed. */
export function sampleGroups(count: number, seed: number, variantsPerGroup = 5): FuzzGroup[] {
  return fc.sample(groupArbitrary(variantsPerGroup), { numRuns: count, seed });
}
