/**
 * The key table (src/app/keys.ts): which key press is which action, and the table in docs/ARCHITECTURE.md kept
 * alike with the one the ? overlay lists.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { KEY_TABLE, keyAction } from '../../src/app/keys';
import { shellEn } from '../../src/i18n/shell.en';
import { shellKo } from '../../src/i18n/shell.ko';

const press = (
  code: string,
  more: Partial<{ key: string; shift: boolean; ctrl: boolean; meta: boolean; alt: boolean }> = {},
) =>
  keyAction({
    code,
    key: more.key ?? '',
    shiftKey: more.shift ?? false,
    ctrlKey: more.ctrl ?? false,
    metaKey: more.meta ?? false,
    altKey: more.alt ?? false,
  });

describe('keyAction', () => {
  it('reads a key by its place, so that P and R work with Korean input (key “ㅔ”, code KeyP)', () => {
    expect(press('KeyP', { key: 'ㅔ' })).toBe('present');
    expect(press('KeyR', { key: 'ㄱ' })).toBe('reset');
    expect(press('Space', { key: ' ' })).toBe('play');
    expect(press('ArrowLeft')).toBe('step');
    expect(press('ArrowRight')).toBe('step');
    expect(press('Escape')).toBe('escape');
    expect(press('PageDown')).toBe('deck');
    expect(press('Slash', { shift: true, key: '?' })).toBe('help');
    expect(press('Minus', { key: '?' })).toBe('help');
  });

  it('undoes with Ctrl+Z or ⌘Z and redoes with the Shift, or Ctrl+Y', () => {
    expect(press('KeyZ', { ctrl: true })).toBe('undo');
    expect(press('KeyZ', { meta: true })).toBe('undo');
    expect(press('KeyZ', { ctrl: true, shift: true })).toBe('redo');
    expect(press('KeyY', { ctrl: true })).toBe('redo');
  });

  it('leaves alone what no chapter uses: other modified keys, Shift+R and Shift+P, a plain slash', () => {
    expect(press('KeyZ')).toBeNull();
    expect(press('KeyP', { ctrl: true })).toBeNull();
    expect(press('KeyR', { alt: true })).toBeNull();
    expect(press('KeyZ', { ctrl: true, alt: true })).toBeNull();
    expect(press('KeyR', { shift: true })).toBeNull();
    expect(press('KeyP', { shift: true })).toBeNull();
    expect(press('Slash', { key: '/' })).toBeNull();
    expect(press('KeyQ', { key: 'q' })).toBeNull();
  });
});

describe('the key table', () => {
  it('names every action once, with a text in both languages', () => {
    expect(new Set(KEY_TABLE.map((row) => row.action)).size).toBe(KEY_TABLE.length);
    for (const row of KEY_TABLE) {
      expect(shellEn[row.what], row.what).toBeTruthy();
      expect(shellKo[row.what], row.what).toBeTruthy();
    }
  });

  it('is the table docs/ARCHITECTURE.md writes under “Keys”, row for row', () => {
    const architecture = readFileSync(new URL('../../docs/ARCHITECTURE.md', import.meta.url), 'utf8');
    const section = architecture.split('\n## Keys\n')[1]!.split('\n## ')[0]!;
    const rows = section
      .split('\n')
      .filter((line) => line.startsWith('| ') && !line.startsWith('| Keys'))
      .map((line) => line.split('|')[1]!.trim());
    expect(rows).toEqual(KEY_TABLE.map((row) => row.keys));
  });
});
