import { describe, expect, it } from 'vitest';
import {
  HOST_RESIZE_SCRIPT,
  componentSnippet,
  embedQuery,
  embedUrls,
  iframeSnippet,
} from '../../src/ui/shell/exportSnippets';

const SPEC = {
  scene: 'hermite',
  params: { g: '0,0;4,0;3,6;3,-6', t: '0.3' },
};

describe('embed snippets', () => {
  it('writes the component with the URL state as attributes', () => {
    expect(componentSnippet(SPEC, 'https://x.org/lab/embed/curves-figure.js')).toBe(
      '<script type="module" src="https://x.org/lab/embed/curves-figure.js"></script>\n' +
        '<curves-figure scene="hermite" g="0,0;4,0;3,6;3,-6" t="0.3"></curves-figure>',
    );
  });

  it('puts a scene’s own settings in params, and parts and projector last', () => {
    const snippet = componentSnippet(
      {
        scene: 'bezier',
        params: { basis: 'bezier', casteljau: '0', tangents: 'full' },
        parts: ['curve', 'matrices'],
        projector: true,
      },
      'c.js',
    );
    expect(snippet).toContain(
      '<curves-figure scene="bezier" basis="bezier" params="casteljau=0&amp;tangents=full" parts="curve matrices" projector></curves-figure>',
    );
  });

  it('writes the lab in space with its dim attribute (issue 18), as the element reads it', () => {
    const params = { basis: 'bezier', g: '0,0,0;1,3,2;5,4,4;6,1,1', t: '0.3', dim: '3' };
    expect(componentSnippet({ scene: 'lab', params }, 'c.js')).toContain(
      '<curves-figure scene="lab" basis="bezier" g="0,0,0;1,3,2;5,4,4;6,1,1" t="0.3" dim="3"></curves-figure>',
    );
    expect(embedQuery({ scene: 'lab', params })).toBe(
      'scene=lab&basis=bezier&g=0,0,0;1,3,2;5,4,4;6,1,1&t=0.3&dim=3',
    );
  });

  it('escapes attribute values', () => {
    expect(componentSnippet({ scene: 'a"b<c' }, 's.js')).toContain('scene="a&quot;b&lt;c"');
  });

  it('writes the iframe URL with the same state as the app’s, sandboxed to scripts', () => {
    expect(embedQuery({ ...SPEC, parts: ['curve', 'plot'] })).toBe(
      'scene=hermite&g=0,0;4,0;3,6;3,-6&t=0.3&parts=curve+plot',
    );
    const snippet = iframeSnippet(SPEC, 'https://x.org/lab/embed.html', 'Hermite — Curves Lab');
    expect(snippet).toContain(
      '<iframe src="https://x.org/lab/embed.html?scene=hermite&amp;g=0,0;4,0;3,6;3,-6&amp;t=0.3" title="Hermite — Curves Lab" sandbox="allow-scripts"',
    );
    expect(snippet.endsWith(HOST_RESIZE_SCRIPT)).toBe(true);
  });

  it('keeps the host script to five lines inside its tag', () => {
    const lines = HOST_RESIZE_SCRIPT.split('\n');
    expect(lines[0]).toBe('<script>');
    expect(lines[lines.length - 1]).toBe('</script>');
    expect(lines.length - 2).toBeLessThanOrEqual(5);
    expect(HOST_RESIZE_SCRIPT).toContain("e.data?.type === 'curves-lab:height'");
    expect(HOST_RESIZE_SCRIPT).toContain('f.contentWindow === e.source');
  });

  it('finds the component and the iframe page beside the app, from any page of it', () => {
    expect(embedUrls('https://x.org/lab/?scene=lab&t=1')).toEqual({
      script: 'https://x.org/lab/embed/curves-figure.js',
      page: 'https://x.org/lab/embed.html',
    });
    expect(embedUrls('https://x.org/lab/index.html').page).toBe('https://x.org/lab/embed.html');
  });
});
