/**
 * index.html's header shell (issue 20: first contentful paint). The app's first paint used to
 * wait for its entry: the header was built by the app, so the page stayed blank until the
 * entry and the chunk beside it had come and run. The build now copies the app's own header,
 * as the prerendered lab has it (scripts/prerender-scenes.mjs), into index.html's `#app`, and
 * the first paint shows it as soon as the page's stylesheet is in. The app replaces it with its
 * live header, box for box the same, when it starts (createPage in src/ui/shell/app.ts).
 *
 * Until then it is a picture: inert (no focus, no clicks, out of the accessibility tree) and
 * aria-disabled (automation waits for the live controls). It is every URL's page, so it names
 * no scene (its scene menu shows an empty first option, which is not the widest: the menu keeps
 * its width) and shows the exports as the live header's first frame does, while the scene
 * loads (aria-disabled). The look of the page (dark, projector, paper) is set by the async
 * scene preload script (scripts/vite-scene-preloads.mjs), mostly before the first paint; a
 * dark system's shell is dark from the stylesheet alone, and without scripts there is no shell
 * (styles.css).
 */

/** The scene whose header the shell copies: every export is enabled there, as on most scenes. */
export const SHELL_SCENE = 'lab';

/** The shell's HTML, from the app's header element (a copy: the element is left alone). */
export function headerShell(header) {
  if (!header) throw new Error('header shell: the app has no header to copy');
  const shell = header.cloneNode(true);
  shell.setAttribute('data-shell', '');
  shell.setAttribute('inert', '');
  shell.setAttribute('aria-disabled', 'true');
  // The prerender's numbers for adoption (src/ui/kit/adoption.ts) are the scene's, not the shell's.
  for (const el of [shell, ...shell.querySelectorAll('[data-h]')]) el.removeAttribute('data-h');
  for (const option of shell.querySelectorAll('option')) option.removeAttribute('selected');
  const first = shell.querySelector('option');
  if (first) first.textContent = '';
  for (const button of shell.querySelectorAll('button')) button.removeAttribute('disabled');
  // As src/ui/shell/exportMenu.ts shows them while a scene loads.
  for (const action of shell.querySelectorAll('[data-export]'))
    action.setAttribute('aria-disabled', 'true');
  for (const pressed of shell.querySelectorAll('[aria-pressed]'))
    pressed.setAttribute('aria-pressed', 'false');
  return shell.outerHTML;
}

/** Where index.html's app element is, empty: the shell goes in it. */
const APP_ELEMENT = /(<div id="app"[^>]*>)(<\/div>)/;

/** index.html with the shell in its app element. */
export function withHeaderShell(page, header) {
  if (!APP_ELEMENT.test(page)) throw new Error('header shell: index.html has no empty #app');
  return page.replace(APP_ELEMENT, (_, open, close) => `${open}${header}${close}`);
}
