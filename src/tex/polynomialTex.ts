/** TeX for exact polynomials in t, highest power first (`2t^3 - 3t^2 + 1`). */
import type { Polynomial } from '../math/polynomial';

/** One term's power of the variable: `t^3`, `t`, or nothing for the constant. */
function powerTex(power: number, variable: string): string {
  if (power === 0) return '';
  if (power === 1) return variable;
  return `${variable}^{${power}}`;
}

/** A polynomial given by its coefficients, highest power first, as TeX. */
export function polynomialTex(p: Polynomial, variable = 't'): string {
  const degree = p.length - 1;
  const terms: string[] = [];
  p.forEach((coefficient, index) => {
    if (coefficient.isZero()) return;
    const power = degree - index;
    const negative = coefficient.sign() < 0;
    const magnitude = negative ? coefficient.neg() : coefficient;
    const isOne = magnitude.num === 1n && magnitude.den === 1n;
    let body: string;
    if (power === 0) {
      body =
        magnitude.den === 1n
          ? magnitude.num.toString()
          : `\\tfrac{${magnitude.num}}{${magnitude.den}}`;
    } else if (isOne) {
      body = powerTex(power, variable);
    } else if (magnitude.den === 1n) {
      body = `${magnitude.num}${powerTex(power, variable)}`;
    } else {
      body = `\\tfrac{${magnitude.num}}{${magnitude.den}}${powerTex(power, variable)}`;
    }
    if (terms.length === 0) terms.push(negative ? `-${body}` : body);
    else terms.push(negative ? `- ${body}` : `+ ${body}`);
  });
  return terms.length === 0 ? '0' : terms.join(' ');
}

/** The Bernstein polynomial B_{i,n}(t) = C(n,i) t^i (1-t)^(n-i) in its factored form, as TeX. */
export function bernsteinTex(n: number, i: number, variable = 't'): string {
  let coefficient = 1;
  for (let k = 1; k <= i; k++) coefficient = (coefficient * (n - i + k)) / k;
  const power = (base: string, e: number): string =>
    e === 0 ? '' : e === 1 ? base : `${base}^{${e}}`;
  const parts = [
    coefficient === 1 ? '' : String(coefficient),
    power(variable, i),
    power(`(1-${variable})`, n - i),
  ];
  const body = parts.join('');
  return body === '' ? '1' : body;
}
