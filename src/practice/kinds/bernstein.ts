/**
 * bernstein: B_{i,n}(t) = C(n, i) t^i (1 − t)^(n − i) for n from 2 to 5, and where B_{i,n}
 * peaks on [0, 1] (at t = i/n).
 */

import type { Rational } from '../../math';
import { binomial } from '../../math';
import type { Random } from '../random';
import type { Exercise } from '../types';
import { INTERIOR_T, R, FRIENDLY, urlNumber } from '../exact';
import { liveLabel } from '../draw';
import { answerTexOf, gridPart } from '../parts';
import { numTex, smallTex } from '../tex';
import { bernsteinTex } from '../../tex/polynomialTex';

/** Degrees 2 … 5: degree 1 is a straight line, and beyond 5 the numbers stop being friendly. */
export const MIN_BERNSTEIN_DEGREE = 2;
export const MAX_BERNSTEIN_DEGREE = 5;

/** B_{i,n}(t) by its definition, exactly. */
export function bernsteinValue(n: number, i: number, t: Rational): Rational {
  return R(binomial(n, i))
    .mul(t.pow(i))
    .mul(
      R(1)
        .sub(t)
        .pow(n - i),
    );
}

/** The parameters whose n-th powers stay within the denominator bound (1/4 and n = 4: 256). */
export function bernsteinParameters(n: number): Rational[] {
  return INTERIOR_T.filter((t) => t.den ** BigInt(n) <= FRIENDLY.maxDenominator);
}

const name = (n: number, i: number, t?: Rational): string =>
  `B_{${i},${n}}${t === undefined ? '' : `(${smallTex(t)})`}`;

/** base^e with e = 1 written plainly and e = 0 left out (''). */
const power = (base: string, e: number): string =>
  e === 0 ? '' : e === 1 ? base : `${base}^{${e}}`;

/** c·x^a·y^b with the factors whose exponent is 0 left out: `6\cdot(\tfrac13)^{2}\cdot(\tfrac23)^{2}`. */
function productTex(coefficient: number, factors: readonly (readonly [string, number])[]): string {
  const parts = coefficient === 1 ? [] : [String(coefficient)];
  for (const [base, e] of factors) if (e > 0) parts.push(power(base, e));
  return parts.length === 0 ? '1' : parts.join('\\cdot ');
}

/** The value worked out: c·(t)^i·(1 − t)^(n−i), then the powers as numbers (when any is a power), then the result. */
function valueTex(n: number, i: number, t: Rational, value: Rational): string {
  const s = R(1).sub(t);
  const c = binomial(n, i);
  const wrap = (x: Rational): string => `(${smallTex(x)})`;
  const lines = [
    productTex(c, [
      [wrap(t), i],
      [wrap(s), n - i],
    ]),
  ];
  // The powers as numbers, when that is a step of its own (not for one bare factor like (1/2)^4).
  const factors = (i > 0 ? 1 : 0) + (n - i > 0 ? 1 : 0);
  if ((i > 1 || n - i > 1) && (c !== 1 || factors > 1)) {
    lines.push(
      productTex(c, [
        [smallTex(t.pow(i)), Math.min(i, 1)],
        [smallTex(s.pow(n - i)), Math.min(n - i, 1)],
      ]),
    );
  }
  return `${name(n, i, t)} = ${[...lines, numTex(value)].join(' = ')}`;
}

function peakText(n: number, i: number): string {
  if (i === 0)
    return `$${name(n, 0)}(t) = ${power('(1-t)', n)}$ only falls on $[0, 1]$: it is largest at $t = 0$, where it is 1.`;
  if (i === n)
    return `$${name(n, n)}(t) = ${power('t', n)}$ only rises on $[0, 1]$: it is largest at $t = 1$, where it is 1.`;
  const factors = [power('t', i - 1), power('(1-t)', n - i - 1)].filter((f) => f !== '').join('');
  return `Its derivative is $\\binom{${n}}{${i}}\\, ${factors}\\,(${i} - ${n}t)$, zero inside $[0, 1]$ only at $t = \\tfrac{${i}}{${n}}$: there $${name(n, i)}$ is largest.`;
}

export function bernsteinExercise(random: Random, seed: number): Exercise {
  const n = random.int(MIN_BERNSTEIN_DEGREE, MAX_BERNSTEIN_DEGREE);
  const i = random.int(0, n);
  const t = random.pick(bernsteinParameters(n));
  const value = bernsteinValue(n, i, t);
  const peak = R(i, n);
  const s = R(1).sub(t);
  const c = binomial(n, i);
  const parts = [
    gridPart({
      id: 'value',
      prompt: `The value at $t = ${smallTex(t)}$:`,
      lhsTex: `${name(n, i, t)} =`,
      answers: [[value]],
      label: () => `B(${i},${n}) at t = ${t.toString()}`,
    }),
    gridPart({
      id: 'peak',
      prompt: `Where on $[0, 1]$ is $${name(n, i)}(t)$ largest?`,
      lhsTex: 't_{\\max} =',
      answers: [[peak]],
      label: () => `t where B(${i},${n}) is largest`,
    }),
  ];
  return {
    kind: 'bernstein',
    seed,
    title: 'Bernstein polynomials',
    prompt: `The Bernstein polynomials of degree $n$ are $B_{i,n}(t) = \\binom{n}{i}\\, t^{i}(1-t)^{n-i}$ (for $n = 3$ the Bezier blending functions). For $n = ${n}$ and $i = ${i}$, find $${name(n, i)}$ at $t = ${smallTex(t)}$, and the $t$ where it is largest.`,
    givens: [
      { name: 'B', tex: `B_{i,n}(t) = \\binom{n}{i}\\, t^{i}(1-t)^{n-i}` },
      { name: 'n', tex: `n = ${n},\\quad i = ${i}` },
      { name: 't', tex: `t = ${numTex(t)}` },
    ],
    parts,
    solution: {
      steps: [
        {
          text: `With $\\binom{${n}}{${i}} = ${c}$:`,
          tex: `${name(n, i)}(t) = ${bernsteinTex(n, i)}`,
        },
        {
          text: `At $t = ${smallTex(t)}$, $1 - t = ${smallTex(s)}$:`,
          tex: valueTex(n, i, t, value),
        },
        { text: peakText(n, i), tex: `t_{\\max} = ${numTex(peak)}` },
      ],
      answerTex: answerTexOf(parts),
    },
    live: {
      scene: 'bernstein',
      params: { scene: 'bernstein', n: String(n), t: urlNumber(t), i: String(i) },
      label: liveLabel('bernstein'),
    },
    data: { kind: 'bernstein', n, i, t },
  };
}
