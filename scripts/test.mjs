// `npm test`: every check, both cores busy. The format check, lint, typecheck and unit tests
// run beside the build and the e2e suite instead of before them: the suite waits on frames and
// on the browser for a seventh of its time, and the checks fill that. The e2e output streams as
// it comes; each check prints one line when it passes, or its whole output when it fails. A
// failure stops the e2e suite (the run is red anyway) and the exit code is non-zero.
import { spawn } from 'node:child_process';

/** A step is an npm script; `after` names the step whose success it waits for. */
const STEPS = [
  { name: 'build', script: 'build' },
  { name: 'e2e', script: 'test:e2e', after: 'build', live: true },
  { name: 'format', script: 'format:check' },
  { name: 'lint', script: 'lint' },
  { name: 'typecheck', script: 'typecheck' },
  { name: 'unit', script: 'test:unit' },
];

const only = process.argv.slice(2);
const steps = only.length ? STEPS.filter((s) => only.includes(s.name)) : STEPS;
const running = new Map();
const failed = [];
const started = Date.now();

function seconds(since) {
  return `${((Date.now() - since) / 1000).toFixed(1)} s`;
}

function run(step) {
  return new Promise((resolve) => {
    const begun = Date.now();
    // Its own process group, so stopping it stops what npm started (the server, the browsers).
    const child = spawn('npm', ['run', '--silent', step.script], {
      stdio: step.live ? 'inherit' : ['ignore', 'pipe', 'pipe'],
      detached: true,
    });
    running.set(step.name, child);
    let output = '';
    child.stdout?.on('data', (d) => (output += d));
    child.stderr?.on('data', (d) => (output += d));
    child.on('close', (code, signal) => {
      running.delete(step.name);
      const ok = code === 0;
      if (signal && !ok && failed.length) {
        console.log(`test: ${step.name} stopped after ${seconds(begun)} (another step failed)`);
      } else if (ok) {
        console.log(`test: ${step.name} passed in ${seconds(begun)}`);
      } else {
        failed.push(step.name);
        if (output) console.log(`\n----- ${step.name} -----\n${output.trimEnd()}\n`);
        console.log(`test: ${step.name} FAILED (exit ${code ?? signal}) after ${seconds(begun)}`);
        stopLongSteps();
      }
      resolve(ok);
    });
  });
}

/**
 * After a failure: the short checks finish and report; the build and e2e suite stop. SIGINT, as
 * Ctrl-C would send it to them all: Playwright then stops its web server too.
 */
function stopLongSteps() {
  for (const name of ['build', 'e2e']) stop(running.get(name), 'SIGINT');
}

function stop(child, signal) {
  try {
    if (child?.pid) process.kill(-child.pid, signal);
  } catch {
    // Already gone.
  }
}

// Ctrl-C reaches only this process (each step has its own group): pass it on, leave nothing.
for (const signal of ['SIGINT', 'SIGTERM']) {
  process.on(signal, () => {
    for (const child of running.values()) stop(child, signal);
    process.exit(130);
  });
}

const results = new Map();
for (const step of steps) {
  const dependency = step.after && steps.find((s) => s.name === step.after);
  const start = dependency
    ? results.get(dependency.name).then((ok) => (ok && !failed.length ? run(step) : false))
    : run(step);
  results.set(step.name, start);
}
await Promise.all(results.values());

if (failed.length) {
  console.log(`test: failed: ${failed.join(', ')} (${seconds(started)} in all)`);
  process.exit(1);
}
console.log(`test: all ${steps.length} steps passed in ${seconds(started)}`);
