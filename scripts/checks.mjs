// `npm run lint` and the first step of `npm test`: ESLint, Prettier and the type check, side by side. Each is one
// process on one core, so on a 2-core machine the three take about as long as ESLint alone; their output is
// printed whole, one after another, and the step fails when any of them does.
import { spawn } from 'node:child_process';

const CHECKS = [
  ['eslint', ['.']],
  ['prettier', ['--check', '.']],
  ['tsc', ['--noEmit', '-p', '.']],
];

const run = ([command, args]) =>
  new Promise((resolve) => {
    const child = spawn('npx', ['--no-install', command, ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
    let output = '';
    child.stdout.on('data', (chunk) => (output += chunk));
    child.stderr.on('data', (chunk) => (output += chunk));
    child.on('close', (code) => resolve({ name: [command, ...args].join(' '), code, output }));
  });

const results = await Promise.all(CHECKS.map(run));
for (const { name, code, output } of results) {
  console.log(`${code === 0 ? '✓' : '✗'} ${name}`);
  if (output.trim() && code !== 0) console.log(output.trimEnd());
}
process.exit(results.every((r) => r.code === 0) ? 0 : 1);
