import { describe, expect, it } from 'vitest';
import { SvgPen, escapeXml } from '../../src/render/svgPen';
import { drawArrow, drawHandle, haloText } from '../../src/render/shapes';

describe('SvgPen: canvas drawing recorded as SVG', () => {
  it('writes a stroked polyline with the pen’s style, and a filled one', () => {
    const pen = new SvgPen(100, 50);
    pen.strokeStyle = '#123456';
    pen.lineWidth = 3;
    pen.lineCap = 'round';
    pen.setLineDash([6, 5]);
    pen.beginPath();
    pen.moveTo(0, 0);
    pen.lineTo(10.004, 20);
    pen.lineTo(30, 40);
    pen.stroke();
    pen.fillStyle = 'rgba(0, 0, 255, 0.5)';
    pen.closePath();
    pen.fill();
    const svg = pen.toString();
    expect(svg).toContain(
      '<path d="M0 0L10 20L30 40" fill="none" stroke="#123456" stroke-width="3" stroke-linecap="round" stroke-dasharray="6 5"/>',
    );
    expect(svg).toContain('<path d="M0 0L10 20L30 40Z" fill="rgba(0, 0, 255, 0.5)"/>');
    expect(
      svg.startsWith(
        '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50" viewBox="0 0 100 50">',
      ),
    ).toBe(true);
  });

  it('keeps state on a stack like the canvas: save, change, restore', () => {
    const pen = new SvgPen(10, 10);
    pen.fillStyle = '#111111';
    pen.save();
    pen.fillStyle = '#222222';
    pen.globalAlpha = 0.25;
    pen.fillRect(0, 0, 1, 1);
    pen.restore();
    pen.fillRect(2, 2, 1, 1);
    const svg = pen.toString();
    expect(svg).toContain('<rect x="0" y="0" width="1" height="1" fill="#222222" opacity="0.25"/>');
    expect(svg).toContain('<rect x="2" y="2" width="1" height="1" fill="#111111"/>');
  });

  it('draws a full circle as two half arcs ending where it started', () => {
    const pen = new SvgPen(20, 20);
    pen.beginPath();
    pen.arc(10, 10, 5, 0, Math.PI * 2);
    pen.fill();
    expect(pen.toString()).toContain('d="M15 10A5 5 0 1 1 5 10A5 5 0 1 1 15 10"');
  });

  it('draws a partial arc with the canvas’s sense of direction (y down, clockwise by default)', () => {
    const pen = new SvgPen(20, 20);
    pen.beginPath();
    pen.arc(0, 0, 10, 0, Math.PI / 2);
    pen.stroke();
    pen.beginPath();
    pen.arc(0, 0, 10, 0, Math.PI / 2, true);
    pen.stroke();
    const svg = pen.toString();
    // Clockwise a quarter: small arc, sweep 1, to (0, 10). Counter-clockwise: the long way, sweep 0.
    expect(svg).toContain('d="M10 0A10 10 0 0 1 0 10"');
    expect(svg).toContain('d="M10 0A10 10 0 1 0 0 10"');
  });

  it('writes text with its font, alignment and baseline, escaped', () => {
    const pen = new SvgPen(50, 50);
    pen.font = '600 13px "Segoe UI", sans-serif';
    pen.textAlign = 'center';
    pen.textBaseline = 'top';
    pen.fillStyle = '#000';
    pen.fillText('Q(0.3) <&>', 5, 6);
    expect(pen.toString()).toContain(
      '<text x="5" y="6" fill="#000" style="font: 600 13px &quot;Segoe UI&quot;, sans-serif" text-anchor="middle" dominant-baseline="text-before-edge">Q(0.3) &lt;&amp;&gt;</text>',
    );
  });

  it('records the shared marks: arrows, handles and halo labels', () => {
    const pen = new SvgPen(100, 100);
    drawArrow(pen, [0, 0], [50, 0], '#ff0000', 2);
    drawHandle(pen, [20, 20], {
      color: '#0072B2',
      ring: '#fff',
      radius: 7,
      shape: 'point',
      emphasis: 'none',
    });
    drawHandle(pen, [40, 40], {
      color: '#009E73',
      ring: '#fff',
      radius: 6,
      shape: 'tangent',
      emphasis: 'hover',
    });
    haloText(pen, 'P1', 30, 14, '#0072B2', '#fff', '700 14px sans-serif');
    const svg = pen.toString();
    expect(svg).toMatch(/<path d="M0 0L[\d.]+ 0" fill="none" stroke="#ff0000"/);
    expect(svg).toMatch(/<path d="[^"]*Z" fill="#ff0000"/);
    expect(svg).toMatch(/<path d="M27 20A7 7 0 1 1 13 20A7 7 0 1 1 27 20" fill="#0072B2"/);
    expect(svg).toMatch(/fill="#009E73"/);
    expect(svg.match(/>P1<\/text>/g)).toHaveLength(9);
  });

  it('ignores non-finite points and bad dash patterns, as the canvas does', () => {
    const pen = new SvgPen(10, 10);
    pen.setLineDash([4, -1]);
    pen.beginPath();
    pen.moveTo(NaN, 1);
    pen.lineTo(1, 1);
    pen.lineTo(Infinity, 2);
    pen.lineTo(2, 2);
    pen.stroke();
    expect(pen.toString()).toContain(
      '<path d="M1 1L2 2" fill="none" stroke="#000000" stroke-width="1"/>',
    );
  });

  it('draws a part of a composed picture in its own box, clipped, its state its own', () => {
    const pen = new SvgPen(300, 100);
    pen.strokeStyle = '#111111';
    pen.beginPart(200, 10, 80, 60, 'plot');
    pen.strokeStyle = '#ff0000';
    pen.globalAlpha = 0.5;
    pen.beginPath();
    pen.moveTo(0, 0);
    pen.lineTo(80, 60);
    pen.stroke();
    pen.endPart();
    pen.beginPath();
    pen.moveTo(0, 0);
    pen.lineTo(1, 1);
    pen.stroke();
    const svg = pen.toString();
    const id = /<clipPath id="([^"]+)"><rect width="80" height="60"\/><\/clipPath>/.exec(svg)?.[1];
    expect(id).toMatch(/part-1$/);
    expect(svg).toContain(
      `<g class="figure-part" data-part="plot" transform="translate(200 10)" clip-path="url(#${id})"><path d="M0 0L80 60" fill="none" stroke="#ff0000" stroke-width="1" opacity="0.5"/></g>`,
    );
    // After the part, the pen is as it was before it.
    expect(svg).toContain(
      '<path d="M0 0L1 1" fill="none" stroke="#111111" stroke-width="1"/></svg>',
    );
    expect(new SvgPen(10, 10).toString()).not.toContain('<defs>');
  });

  it('escapes XML', () => {
    expect(escapeXml('a<b & "c">')).toBe('a&lt;b &amp; &quot;c&quot;&gt;');
  });
});
