/**
 * What of the algebra chapter needs a real browser: the table's cells are one radio group that the arrow keys walk,
 * and typed components wait while Tab moves between them and apply when the focus leaves the four. The table and its
 * cycle, pq beside qp, the matrices of eqs. (11.27) and (11.28), the conjugate and magnitude checks, normalizing,
 * the messages for bad components, the URL and a reload are tests/dom/algebra.test.ts. Loading, embedding, hostile
 * URLs, axe, Korean and leaks are contract.spec.ts, for every chapter.
 */
import type { Page } from '@playwright/test';
import { test, expect, open, chapterState, hashParams, typeInto } from './fixtures';

interface AlgebraState {
  p: { x: number; y: number; z: number; w: number };
}

const equation = (page: Page) => page.locator('.algebra-equation');
const field = (page: Page, name: 'p' | 'q', component: 'x' | 'y' | 'z' | 'w') =>
  page.locator(`[data-quat="${name}"] input[data-component="${component}"]`);
const message = (page: Page, name: 'p' | 'q') => page.locator(`[data-quat="${name}"] .general-quat-message`);

test('the table’s cells are one radio group: the arrow keys walk along the row, and the cell is in the URL · typed components wait while Tab moves between them, and apply when the focus leaves the four', async ({
  page,
}) => {
  await test.step('the table’s cells are one radio group: the arrow keys walk along the row, and the cell is in the URL', async () => {
    await open(page, './#/algebra?a=j&b=i&p=0,0,0,0&lang=en');
    await page.locator('input[data-cell="ji"]').click();
    await expect(equation(page)).toHaveText('ji = −k');
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('j² = −1');
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('jk = i');
    await page.keyboard.press('ArrowRight');
    await expect(equation(page)).toHaveText('j·1 = j');
    await expect.poll(async () => (await hashParams(page)).toString()).toContain('a=j&b=1');
  });
  await test.step('typed components wait while Tab moves between them, and apply when the focus leaves the four', async () => {
    // The trap of the classroom trial: typed components no longer wait silently for Apply. While typed they say
    // they are pending; Tab to the next component keeps waiting; leaving the four applies them.
    await typeInto(page, field(page, 'p', 'x'), '3', { enter: false });
    await expect(message(page, 'p')).toHaveText('Not applied yet: press Enter, or leave these fields.');
    await expect(page.locator('.general-quat[data-quat="p"]')).toHaveAttribute('data-pending', 'true');
    await page.keyboard.press('Tab');
    await expect(page.locator('.general-quat[data-quat="p"]')).toHaveAttribute('data-pending', 'true');
    expect((await chapterState<AlgebraState>(page)).p).toEqual({ x: 0, y: 0, z: 0, w: 0 });
    await field(page, 'q', 'x').focus();
    await expect.poll(async () => (await hashParams(page)).get('p')).toBe('3,0,0,0');
    await expect(message(page, 'p')).toHaveText('');
    await expect(page.locator('.general-quat[data-quat="p"]')).not.toHaveAttribute('data-pending', 'true');
  });
});
