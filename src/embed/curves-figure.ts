/**
 * Entry of `embed/curves-figure.js`: defines `<curves-figure>`.
 *
 *   <script type="module" src="https://…/embed/curves-figure.js"></script>
 *   <curves-figure scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3"></curves-figure>
 */
import { defineCurvesFigure } from './element';

defineCurvesFigure();

export { CurvesFigureElement, defineCurvesFigure } from './element';
export type { CurvesFigureDetail } from './element';
