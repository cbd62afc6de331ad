// @vitest-environment happy-dom
/** Every chapter's draws against what they declare they read (reads.ts), each chapter through its own seeded run. */
import { describe } from 'vitest';
import { CHAPTER_IDS } from '../../src/app/registry';
import { itDrawsWhatItReads } from './reads';

describe('a draw runs whenever what it reads was set', () => {
  for (const id of CHAPTER_IDS) itDrawsWhatItReads(id);
});
