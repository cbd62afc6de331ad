import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/setup.ts'],
    // A DOM test mounts a whole chapter (its modules, KaTeX, the first redraw): under a second on an idle machine,
    // several times that on a busy 2-core one, where 5 s would be too near.
    testTimeout: 20_000,
    // Vitest leaves one core of two to itself by default; the test files are the only work while they run.
    maxWorkers: 2,
    // A worker runs its files one after another in one module graph: three.js, KaTeX and each chapter are imported
    // once per worker, not once per file (94 s → 56 s here). No test relies on a fresh graph: each mounts and
    // disposes its own chapter, and the suite passes with its files shuffled (--sequence.shuffle.files).
    isolate: false,
  },
});
