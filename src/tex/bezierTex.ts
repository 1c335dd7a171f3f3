/**
 * The Bezier scene's TeX: M_b = M_h · M_hb derived exactly, G_h = M_hb · G_b, and the
 * tangents R1 = 3(P2 − P1), R4 = 3(P4 − P3) with the current points' numbers.
 */
import type { GeometryVector } from '../math/geometryVector';
import type { Vec2 } from '../math/vector';
import { hermiteFromBezier } from '../math/bezier';
import { hermiteBasis } from '../math/hermite';
import { multiplyExact } from '../math/rationalMatrix';
import type { Colors } from './curveTex';
import { exactTex, geometryTex } from './curveTex';
import type { TexEquation } from './latex';
import { colorTex } from './matrixTex';
import { bold, labelTex } from './names';
import { pointTex } from './number';

/** The scene's colours: G_h's rows (P1, P4, R1, R4) and G_b's (P1 … P4). */
export interface BezierColors {
  readonly hermite: Colors;
  readonly bezier: Colors;
}

/**
 * M_h, M_hb and M_b = M_h · M_hb, exact, the product computed by the math core. A column of a
 * factor wears the colour of the geometry row it multiplies.
 */
export function bezierBasisEquations(
  colors: BezierColors,
): Record<'mh' | 'mhb' | 'mb', TexEquation> {
  const mh = hermiteBasis();
  const mhb = hermiteFromBezier();
  return {
    mh: { symbol: bold('M', 'h'), tex: exactTex(mh, colors.hermite) },
    mhb: { symbol: bold('M', 'hb'), tex: exactTex(mhb, colors.bezier) },
    mb: {
      symbol: bold('M', 'b'),
      relation: `${bold('M', 'h')}${bold('M', 'hb')}`,
      tex: exactTex(multiplyExact(mh, mhb), colors.bezier),
    },
  };
}

/** G_h = M_hb · G_b for the Bezier points `gb`, whose Hermite geometry is `gh`. */
export function conversionEquations(
  gb: GeometryVector,
  gh: GeometryVector,
  colors: BezierColors,
): TexEquation[] {
  return [
    {
      symbol: bold('G', 'h'),
      relation: `${bold('M', 'hb')}${bold('G', 'b')}`,
      tex: geometryTex(gh, colors.hermite),
    },
    { symbol: bold('M', 'hb'), tex: exactTex(hermiteFromBezier(), colors.bezier) },
    { symbol: bold('G', 'b'), tex: geometryTex(gb, colors.bezier) },
  ];
}

/** How each end tangent comes from the points (the slide's "R2" is R4: ERRATA item 2). */
const TANGENT_RULES = {
  R1: '3(\\mathbf{P}_2 - \\mathbf{P}_1)',
  R4: '3(\\mathbf{P}_4 - \\mathbf{P}_3)',
} as const;

/** `R1 = 3(P2 − P1) = 3((x2, y2) − (x1, y1)) = (x, y)`, from `from` to `to`, the tangent `r`. */
export function tangentTex(
  name: keyof typeof TANGENT_RULES,
  from: Vec2,
  to: Vec2,
  r: Vec2,
  color?: string,
): string {
  const numbers = `3\\,\\bigl(${pointTex(to)} - ${pointTex(from)}\\bigr)`;
  return `${colorTex(labelTex(name), color)} = ${TANGENT_RULES[name]} = ${numbers} = ${colorTex(pointTex(r), color)}`;
}
