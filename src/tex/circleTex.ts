/** The representations scene's circle of radius 2 in its explicit form, as TeX. */
import { colorTex } from './matrixTex';

/** y = +√(4 − x²) or y = −√(4 − x²): two functions of x, each half in its colour as drawn. */
export function explicitCircleTex(upper: string, lower: string): string {
  return `y = ${colorTex('+\\sqrt{4 - x^2}', upper)} \\;\\text{or}\\; y = ${colorTex('-\\sqrt{4 - x^2}', lower)}`;
}
