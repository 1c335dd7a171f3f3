/**
 * The lab's URL: the 2D contract as it was (`basis`, `g=x,y;…`, `t`), and in space `dim=3` with
 * `g=x,y,z;…` (PRODUCT.md). Without `dim` every URL means what it meant; `dim=2` is the plane
 * said out loud. In 3D a `g` of four x,y rows is the plane's curve lifted to z = 0, so a 2D link
 * with `dim=3` added opens the same curve in space. Pure: runs in Node.
 */
import type { GeometryVector3 } from '../../../math';
import { parseCurveScene } from '../../parts/curveScene';
import type { Parsed } from '../../kit/urlState';
import { curveParams, parseGeometryRows, quote, urlText } from '../../kit/urlState';
import type { LabState } from './labState';
import { FLAT, defaultLabState, labGeometry3, withGeometry3 } from './labState';

export function parseLabParams(params: URLSearchParams): Parsed<LabState> {
  const dimRaw = params.get('dim');
  const dimMessages =
    dimRaw === null || dimRaw === '2' || dimRaw === '3'
      ? []
      : [`dim=${quote(dimRaw)} was ignored: the lab shows the curve in 2 or 3 dimensions.`];
  if (dimRaw !== '3') {
    const plane = parseCurveScene('lab', params);
    return {
      value: { ...plane.value, dim: 2, z: FLAT },
      messages: [...dimMessages, ...plane.messages],
    };
  }
  // Basis and t as in the plane; G read here, in three columns.
  const own = new URLSearchParams(params);
  own.delete('g');
  const rest = parseCurveScene('lab', own);
  const base = { ...defaultLabState(rest.value.basis, 3), t: rest.value.t };
  const gRaw = params.get('g');
  if (gRaw === null) return { value: base, messages: rest.messages };
  const g = readSpaceGeometry(gRaw);
  if (!g.ok)
    return {
      value: base,
      messages: [...rest.messages, `The geometry g=${quote(gRaw)} was ignored: ${g.why}`],
    };
  return { value: withGeometry3(base, g.value), messages: rest.messages };
}

/** Four x,y,z rows; or four x,y rows, on the ground. */
function readSpaceGeometry(
  raw: string,
): { ok: true; value: GeometryVector3 } | { ok: false; why: string } {
  const space = parseGeometryRows(raw, 3);
  if (space.ok) return { ok: true, value: space.value as unknown as GeometryVector3 };
  const plane = parseGeometryRows(raw, 2);
  if (plane.ok)
    return {
      ok: true,
      value: plane.value.map(([x, y]) => [x, y, 0]) as unknown as GeometryVector3,
    };
  return space;
}

/** The URL of a state: the plane's keys as before; in 3D `dim=3` and G's three columns. */
export function labParams(s: LabState): Record<string, string> {
  const plane = curveParams(s.basis, s.geometry, s.t);
  if (s.dim === 2) return plane;
  const g = labGeometry3(s)
    .map((p) => p.map(urlText).join(','))
    .join(';');
  return { ...plane, g, dim: '3' };
}
