// `npm run lint` and the first step of `npm test`: ESLint, Prettier and the type check, side by side. Each is one
// process on one core, so on a 2-core machine the three take about as long as ESLint alone. Each runs from its own
// package's bin script with this Node (no npx, no PATH lookup), its output is printed whole when it fails, and the
// step fails when any of them does — also when one could not start, which is said.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const require = createRequire(import.meta.url);

/** The path of a package's bin script (`bin` is the name in its package.json's bin map, or its only bin). */
function binOf(pkg, bin = pkg) {
  const manifest = require.resolve(`${pkg}/package.json`);
  const { bin: bins } = JSON.parse(readFileSync(manifest, 'utf8'));
  return join(dirname(manifest), typeof bins === 'string' ? bins : bins[bin]);
}

const CHECKS = [
  { name: 'eslint .', script: binOf('eslint'), args: ['.'] },
  { name: 'prettier --check .', script: binOf('prettier'), args: ['--check', '.'] },
  { name: 'tsc --noEmit -p .', script: binOf('typescript', 'tsc'), args: ['--noEmit', '-p', '.'] },
];

const run = ({ name, script, args }) =>
  new Promise((resolve) => {
    let output = '';
    const child = spawn(process.execPath, [script, ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    child.stdout.on('data', (chunk) => (output += chunk));
    child.stderr.on('data', (chunk) => (output += chunk));
    child.on('error', (error) => resolve({ name, ok: false, output: `could not start: ${error.message}` }));
    child.on('close', (code, signal) =>
      resolve({ name, ok: code === 0, output: signal ? `${output}\nstopped by ${signal}` : output }),
    );
  });

const results = await Promise.all(CHECKS.map(run));
for (const { name, ok, output } of results) {
  console.log(`${ok ? '✓' : '✗'} ${name}`);
  if (!ok) console.log(output.trim() || '(it printed nothing, and exited with an error)');
}
process.exit(results.every((r) => r.ok) ? 0 : 1);
