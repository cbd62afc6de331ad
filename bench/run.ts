/**
 * `npm run bench`: the math benchmark (math.bench.ts), then the page benchmarks (pages.bench.ts: load, first frame,
 * frame time, idle). `npm run bench -- --write` writes both into bench/RESULTS.md; `--math` or `--pages` runs one.
 */
const only = process.argv.includes('--math') ? 'math' : process.argv.includes('--pages') ? 'pages' : null;
if (only !== 'pages') await import('./math.bench');
if (only !== 'math') {
  const { runPageBenchmarks } = await import('./pages.bench');
  await runPageBenchmarks();
}

export {};
