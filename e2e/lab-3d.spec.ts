/**
 * The lab in 3D (issue 18, item 3): the `2D / 3D` switch, G and C 4×3 and Q(t) 1×3 typeset in
 * the same data-matrix elements as in 2D, checked against the math computed here after a drag in
 * each view (3D, top, front, side) and after typing a z; the shape kept in space across every
 * basis; `dim=3` URLs read and written back, every 2D URL as it was; undo and redo; the embed's
 * `dim` attribute, with its TeX (4×3) and SVG.
 */
import type { Page } from '@playwright/test';
import type { BasisId } from '../src/math';
import { basis, coefficients, convertGeometry, evaluate } from '../src/math';
import { project } from '../src/render/camera3d';
import {
  expect,
  openApp,
  parseBmatrix,
  readNumbers,
  settled,
  sharedPageTest as test,
  texNumber,
} from './fixtures';
import type { Vec3 } from './spaceViewPage';
import { camera, dragBy, onPage, stage } from './spaceViewPage';

test.describe.configure({ timeout: 60_000 });

const SPACE_G = '0,0,0;1,3,2;5,4,4;6,1,1';
const SPACE_ROWS: Vec3[] = [
  [0, 0, 0],
  [1, 3, 2],
  [5, 4, 4],
  [6, 1, 1],
];

/** G, C and Q(t) on the page against C = M·G and Q(t) = T·C computed here from the page's G. */
async function expectProduct(page: Page, id: BasisId, t: number): Promise<number[][]> {
  const g = await readNumbers(page, 'G');
  expect(g).toHaveLength(4);
  for (const row of g) expect(row).toHaveLength(3);
  const c = coefficients(basis(id).matrix, g);
  const shownC = await readNumbers(page, 'C');
  expect(shownC).toHaveLength(4);
  shownC.forEach((row, i) => row.forEach((v, j) => expect(v).toBeCloseTo(c[i]![j]!, 2)));
  const q = await readNumbers(page, 'Q');
  expect(q).toHaveLength(1);
  expect(q[0]).toHaveLength(3);
  evaluate(c, t).forEach((v, j) => expect(q[0]![j]).toBeCloseTo(v, 2));
  return g;
}

const urlParam = (page: Page, key: string): string | null =>
  new URL(page.url()).searchParams.get(key);

test.describe('the lab in 3D', () => {
  test('a dim=3 URL reads back: G and C 4×3, Q(t) 1×3 as computed, and the URL as given', async ({
    page,
  }) => {
    await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
    await expect(page.locator('.lab-dim [data-dim="3"]')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('.space-view')).toHaveCount(1);
    expect(await expectProduct(page, 'bezier', 0.3)).toEqual(SPACE_ROWS);
    await expect.poll(() => urlParam(page, 'g')).toBe(SPACE_G);
    expect(urlParam(page, 'dim')).toBe('3');
    // The table has z inputs, named as the lecture names the rows.
    await expect(page.getByLabel('P3 z', { exact: true })).toHaveValue('4');
    // The weights are the same in any dimension, and the page says so.
    await expect(page.locator('.lab-same-weights')).toContainText(
      'The weights do not depend on the dimension',
    );
  });

  test('every 2D URL means what it meant: no dim, dim=2, and a bad dim said politely', async ({
    page,
  }) => {
    const plane = 'scene=lab&basis=hermite&g=0,0;4,0;3,6;3,-6&t=0.25';
    for (const query of [plane, `${plane}&dim=2`]) {
      await openApp(page, query);
      await expect(page.locator('.space-view')).toHaveCount(0);
      await expect(page.locator('.lab-dim [data-dim="2"]')).toHaveAttribute('aria-pressed', 'true');
      expect(await readNumbers(page, 'G')).toEqual([
        [0, 0],
        [4, 0],
        [3, 6],
        [3, -6],
      ]);
      expect((await readNumbers(page, 'Q'))[0]).toHaveLength(2);
      await expect.poll(() => urlParam(page, 'g')).toBe('0,0;4,0;3,6;3,-6');
      // The scene writes no dim in the plane: a 2D URL stays the 2D URL it always was.
      await expect.poll(() => urlParam(page, 'dim')).toBeNull();
    }
    await openApp(page, `${plane}&dim=4`);
    await expect(page.locator('.notices, [role="status"]').first()).toBeAttached();
    await expect(page.getByText('dim=“4” was ignored')).toBeVisible();
    expect((await readNumbers(page, 'G'))[0]).toHaveLength(2);
  });

  for (const view of ['main', 'top', 'front', 'side'] as const) {
    test(`a drag of P2 in the ${view} view moves it there, and G, C and Q(t) follow`, async ({
      page,
    }) => {
      await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
      if (view !== 'main') await page.getByLabel('Top, front, side').check();
      const start = await onPage(page, view, SPACE_ROWS[1]!);
      await dragBy(page, start, 30, -24);
      const g = await expectProduct(page, 'bezier', 0.3);
      // Only P2 moved, and it moved in the view's plane (the hidden coordinate kept).
      expect([g[0], g[2], g[3]]).toEqual([SPACE_ROWS[0], SPACE_ROWS[2], SPACE_ROWS[3]]);
      expect(g[1]).not.toEqual(SPACE_ROWS[1]);
      const hidden = { top: 2, front: 1, side: 0, main: -1 }[view];
      if (hidden >= 0) expect(g[1]![hidden]).toBe(SPACE_ROWS[1]![hidden]);
      // Drawn under the pointer where it stopped.
      const seen = await onPage(page, view, g[1] as Vec3);
      expect(Math.abs(seen.x - (start.x + 30))).toBeLessThan(4);
      expect(Math.abs(seen.y - (start.y - 24))).toBeLessThan(4);
      // The URL follows, in three coordinates.
      await expect.poll(() => urlParam(page, 'g')).toBe(g.map((r) => r.join(',')).join(';'));
      // Undo puts P2 back; Redo brings the move again.
      await page.keyboard.press('Control+z');
      await settled(page);
      expect(await readNumbers(page, 'G')).toEqual(SPACE_ROWS);
      await page.keyboard.press('Control+Shift+z');
      await settled(page);
      expect(await readNumbers(page, 'G')).toEqual(g);
    });
  }

  test('typing P1 z moves the curve up; orbiting leaves G alone', async ({ page }) => {
    await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
    const z = page.getByLabel('P1 z', { exact: true });
    await z.fill('2.5');
    await z.press('Enter');
    await settled(page);
    const g = await expectProduct(page, 'bezier', 0.3);
    expect(g[0]).toEqual([0, 0, 2.5]);
    // Turn the view by its background: the camera turns, G does not.
    const before = await camera(page, 'main');
    const box = (await stage(page, 'main').locator('canvas').boundingBox())!;
    await dragBy(page, { x: box.x + 12, y: box.y + box.height - 12 }, 80, 0);
    expect((await camera(page, 'main')).yaw).not.toBe(before.yaw);
    expect(await readNumbers(page, 'G')).toEqual(g);
  });

  test('Fit view frames every handle again after a zoom; Reset puts back the curve in space', async ({
    page,
  }) => {
    await openApp(page, `scene=lab&dim=3&basis=hermite&g=0,0,0;4,0,1;3,6,2;3,-6,0&t=0.5`);
    const box = (await stage(page, 'main').locator('canvas').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -400);
    await settled(page);
    const inside = async () => {
      const cam = await camera(page, 'main');
      const g = await readNumbers(page, 'G');
      // P1, P4 and the tangent tips a third along R1 and R4, as drawn.
      const tips: Vec3[] = [
        g[0] as Vec3,
        g[1] as Vec3,
        g[0]!.map((v, j) => v + g[2]![j]! / 3) as Vec3,
        g[1]!.map((v, j) => v - g[3]![j]! / 3) as Vec3,
      ];
      return tips.every((p) => {
        const at = project(cam, p);
        return at.x > 0 && at.y > 0 && at.x < cam.width && at.y < cam.height;
      });
    };
    expect(await inside()).toBe(false);
    await page.getByRole('button', { name: 'Fit view' }).click();
    await settled(page);
    expect(await inside()).toBe(true);
    // Reset keeps the basis and the dimension: the default curve, converted, in space.
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await settled(page);
    await expect(page.locator('.lab-dim [data-dim="3"]')).toHaveAttribute('aria-pressed', 'true');
    const expected = convertGeometry('bezier', 'hermite', SPACE_ROWS as never) as unknown as Vec3[];
    const g = await expectProduct(page, 'hermite', 0.3);
    g.forEach((row, i) => row.forEach((v, j) => expect(v).toBeCloseTo(expected[i]![j]!, 2)));
  });

  test('switching the basis keeps the shape in space; 2D and back keeps the heights', async ({
    page,
  }) => {
    await openApp(page, `scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.3`);
    const q0 = (await readNumbers(page, 'Q'))[0]!;
    for (const id of ['hermite', 'catmull-rom', 'bspline', 'bezier'] as const) {
      await page.locator('#lab-basis').selectOption(id);
      await settled(page);
      const g = await expectProduct(page, id, 0.3);
      const expected = convertGeometry('bezier', id, SPACE_ROWS as never) as unknown as Vec3[];
      g.forEach((row, i) => row.forEach((v, j) => expect(v).toBeCloseTo(expected[i]![j]!, 2)));
      (await readNumbers(page, 'Q'))[0]!.forEach((v, j) => expect(v).toBeCloseTo(q0[j]!, 2));
    }
    await page.locator('.lab-dim [data-dim="2"]').click();
    await settled(page);
    expect(await readNumbers(page, 'G')).toEqual(SPACE_ROWS.map(([x, y]) => [x, y]));
    await expect.poll(() => urlParam(page, 'dim')).toBeNull();
    await page.locator('.lab-dim [data-dim="3"]').click();
    await settled(page);
    expect(await readNumbers(page, 'G')).toEqual(SPACE_ROWS);
  });

  test('the embed: <curves-figure scene="lab" dim="3"> shows the same state, TeX 4×3 and SVG', async ({
    page,
  }) => {
    await page.goto(`./embed.html?scene=lab&dim=3&basis=bezier&g=${SPACE_G}&t=0.5`);
    await page.waitForSelector('html[data-ready="true"]');
    const figure = page.locator('curves-figure');
    await expect(figure).toHaveAttribute('dim', '3');
    const g = await figure.evaluate(
      (el) => el.shadowRoot!.querySelector('[data-matrix="G"] annotation')!.textContent!,
    );
    expect(parseBmatrix(g).map((r) => r.map(texNumber))).toEqual(SPACE_ROWS);
    const tex = await figure.evaluate((el) =>
      (el as HTMLElement & { toTeX(o: object): string }).toTeX({ colors: 'plain' }),
    );
    const line = (name: string) =>
      tex.split('\n').find((l) => l.trim().startsWith(name) && l.includes(' &= '))!;
    const value = (l: string) => parseBmatrix(l).map((r) => r.map(texNumber));
    expect(value(line('\\mathbf{G}_b'))).toEqual(SPACE_ROWS);
    const c = coefficients(basis('bezier').matrix, SPACE_ROWS);
    expect(value(line('\\mathbf{C}'))).toEqual(
      c.map((r) => r.map((v) => Math.round(v * 1000) / 1000)),
    );
    expect(value(line('\\mathbf{Q}(0.5)'))[0]).toHaveLength(3);
    const svg = await figure.evaluate((el) => (el as HTMLElement & { toSVG(): string }).toSVG());
    expect(svg).toContain('<svg');
    expect(svg).toContain('>P3</text>');
  });
});
