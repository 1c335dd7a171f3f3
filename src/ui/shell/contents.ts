/**
 * The landing page: the lecture's table of contents. Each scene has a card
 * with a small preview drawn from the math core, and the lab is one click away.
 */
import { appendChildren, h } from '../kit/dom';
import type { SceneInstance } from '../kit/scene';
import { SCENE_CATALOG as SCENES } from '../scenes/catalog';
import { drawPreview } from './previews';

export function createContents(host: HTMLElement, go: (id: string) => void): SceneInstance {
  const cards = SCENES.map((scene, i) => {
    const canvas = h('canvas', {
      class: 'preview',
      width: 240,
      height: 120,
      'aria-hidden': 'true',
    });
    const link = h(
      'a',
      { class: 'card', href: `?scene=${scene.id}`, 'data-scene': scene.id },
      canvas,
      // The lab is free play, not a step of the lecture: it has no number (its title says Lab).
      ...(scene.id === 'lab' ? [] : [h('span', { class: 'card-number', text: String(i + 1) })]),
      h('span', { class: 'card-title', text: scene.title }),
      h('span', { class: 'card-summary', text: scene.summary }),
    );
    link.addEventListener('click', (e) => {
      if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey) return;
      e.preventDefault();
      go(scene.id);
    });
    drawPreview(canvas, scene.id);
    return h('li', {}, link);
  });
  const lab = h('a', { class: 'chip primary', href: '?scene=lab', text: 'Open the lab' });
  lab.addEventListener('click', (e) => {
    e.preventDefault();
    go('lab');
  });
  const start = h('a', {
    class: 'chip',
    href: `?scene=${SCENES[0]?.id ?? 'lab'}`,
    text: 'Start the lecture →',
  });
  start.addEventListener('click', (e) => {
    e.preventDefault();
    go(SCENES[0]?.id ?? 'lab');
  });
  const element = h(
    'article',
    { class: 'contents' },
    h(
      'header',
      { class: 'contents-head' },
      h('h1', { text: 'Parametric cubic curves, live' }),
      h('p', {
        text: 'A companion to the lecture on curves: Hermite and Bezier curves, basis matrices, geometry vectors, blending functions and continuity. Every number on these pages is computed from Q(t) = T · M · G as you drag.',
      }),
      h('p', { class: 'contents-actions' }, start, lab),
    ),
    h('ol', { class: 'cards' }, ...cards),
  );
  appendChildren(host, element);
  return { destroy: () => element.remove() };
}
