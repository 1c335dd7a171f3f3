/**
 * A QR code as an SVG element: one path of the dark modules on a white square with the
 * standard quiet zone of four modules, so any phone's camera finds it on paper. The payload
 * is kept in `data-payload` (tests and readers compare it with the live URL).
 *
 * The modules come from `qr` (paulmillr/qr): no dependencies, ES modules, about 5 kB gzip
 * for the encoder, and a decoder in the same package that the tests read the code back with.
 */
import encodeQR from 'qr';

const SVG = 'http://www.w3.org/2000/svg';
/** The quiet zone the standard asks for, in modules. */
const QUIET = 4;

/** The modules of `text`, quiet zone included (error correction M: a crease still reads). */
export function qrModules(text: string): boolean[][] {
  return encodeQR(text, 'raw', { ecc: 'medium', border: QUIET });
}

/** One path through every dark module, row by row (runs of modules as one rectangle). */
export function modulesPath(modules: readonly (readonly boolean[])[]): string {
  let d = '';
  modules.forEach((row, y) => {
    let x = 0;
    while (x < row.length) {
      if (!row[x]) {
        x++;
        continue;
      }
      const start = x;
      while (x < row.length && row[x]) x++;
      d += `M${start} ${y}h${x - start}v1h${start - x}z`;
    }
  });
  return d;
}

/** The code of `text` as an <svg> (square, sized by its container's CSS). */
export function qrSvg(text: string, label = `QR code of ${text}`): SVGSVGElement {
  const modules = qrModules(text);
  const size = modules.length;
  const svg = document.createElementNS(SVG, 'svg');
  svg.setAttribute('viewBox', `0 0 ${size} ${size}`);
  svg.setAttribute('class', 'qr-code');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', label);
  svg.setAttribute('data-payload', text);
  svg.setAttribute('shape-rendering', 'crispEdges');
  const background = document.createElementNS(SVG, 'rect');
  background.setAttribute('width', String(size));
  background.setAttribute('height', String(size));
  background.setAttribute('fill', '#ffffff');
  const path = document.createElementNS(SVG, 'path');
  path.setAttribute('d', modulesPath(modules));
  path.setAttribute('fill', '#000000');
  svg.append(background, path);
  return svg;
}
