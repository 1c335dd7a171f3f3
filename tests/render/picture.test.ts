/** A composed picture written as SVG: background, each part a clipped group in its box, titles. */
import { describe, expect, it } from 'vitest';
import type { Picture } from '../../src/render/picture';
import { pictureSvg } from '../../src/render/picture';

const picture: Picture = {
  width: 300,
  height: 200,
  background: '#ffffff',
  parts: [
    {
      x: 10,
      y: 30,
      width: 120,
      height: 80,
      draw(pen) {
        pen.fillStyle = '#0072B2';
        pen.fillRect(0, 0, 5, 5);
      },
    },
    { x: 150, y: 30, width: 120, height: 80, draw: () => undefined },
  ],
  captions: [{ text: 'Q(t)', x: 12, y: 24, font: '600 13px sans-serif', color: '#5b6472' }],
};

describe('pictureSvg', () => {
  const svg = pictureSvg(picture, 'A title');

  it('is a standalone document of the picture’s size with its title', () => {
    expect(svg.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg ')).toBe(true);
    expect(svg).toContain('width="300" height="200" viewBox="0 0 300 200"');
    expect(svg).toContain('<title>A title</title>');
  });

  it('paints the background, then each part in its own translated, clipped group', () => {
    expect(svg).toContain('<rect x="0" y="0" width="300" height="200" fill="#ffffff"/>');
    const groups = [
      ...svg.matchAll(
        /<g class="figure-part" data-part="(\d)" transform="translate\(([\d.]+) ([\d.]+)\)" clip-path="url\(#[^)]+\)">/g,
      ),
    ];
    expect(groups.map((g) => [g[1], g[2], g[3]])).toEqual([
      ['1', '10', '30'],
      ['2', '150', '30'],
    ]);
    expect(svg).toContain('<rect x="0" y="0" width="5" height="5" fill="#0072B2"/>');
  });

  it('writes the titles after the parts, left-aligned on their baseline', () => {
    const caption = svg.indexOf('>Q(t)</text>');
    expect(caption).toBeGreaterThan(svg.lastIndexOf('</g>'));
    expect(svg).toMatch(
      /<text x="12" y="24" fill="#5b6472" style="font: 600 13px sans-serif" text-anchor="start" dominant-baseline="alphabetic">Q\(t\)<\/text>/,
    );
  });
});
