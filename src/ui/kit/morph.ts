/**
 * Turns a formula on the page into another in place (issue 20, the basis switch): the nodes
 * both share stay, with their text and inline style rewritten where they differ, and only the
 * subtrees that differ are put in anew. A new element costs the browser a full style resolution
 * and a layout of its own; one kept costs nothing where it did not change (a switch from Bezier
 * to Catmull–Rom keeps M's brackets, its columns' boxes and most of the legend's spans).
 * The result is equal (`isEqualNode`) to `next` itself, which is left as it was.
 */

/**
 * Whether `next` can be written into `node` rather than replace it: the same element with the
 * same classes (a class written in place would make the browser match the page's selectors
 * against it from inside the script, where a new element is only styled in the frame's pass).
 */
export function canMorph(node: Node, next: Node): boolean {
  if (node.nodeType !== next.nodeType) return false;
  if (node.nodeType !== Node.ELEMENT_NODE) return true;
  const a = node as Element;
  const b = next as Element;
  return (
    a.localName === b.localName &&
    a.namespaceURI === b.namespaceURI &&
    a.getAttribute('class') === b.getAttribute('class')
  );
}

/** Gives `el` exactly the attributes of `next`, writing only those that differ. */
function syncAttributes(el: Element, next: Element): void {
  const wanted = next.attributes;
  for (let i = 0; i < wanted.length; i++) {
    const { name, value } = wanted[i]!;
    if (el.getAttribute(name) !== value) el.setAttribute(name, value);
  }
  if (el.attributes.length === wanted.length) return;
  for (const name of el.getAttributeNames()) if (!next.hasAttribute(name)) el.removeAttribute(name);
}

/**
 * Makes `node` equal to `next` (`canMorph(node, next)`); what differs is copied from `next`.
 * Positional: KaTeX builds the same structure the same way, so the children of two formulas
 * line up until they differ; a child that differs in kind is replaced, its neighbours kept.
 */
export function morphNode(node: Node, next: Node): void {
  if (node.nodeType !== Node.ELEMENT_NODE) {
    if (node.nodeValue !== next.nodeValue) node.nodeValue = next.nodeValue;
    return;
  }
  syncAttributes(node as Element, next as Element);
  let old = node.firstChild;
  for (let child = next.firstChild; child; child = child.nextSibling) {
    if (!old) {
      node.appendChild(child.cloneNode(true));
      continue;
    }
    const following = old.nextSibling;
    if (canMorph(old, child)) morphNode(old, child);
    else node.replaceChild(child.cloneNode(true), old);
    old = following;
  }
  while (old) {
    const extra = old;
    old = old.nextSibling;
    extra.remove();
  }
}
