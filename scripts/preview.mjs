// `vite preview` of a built folder on 127.0.0.1, for the scripts that drive a browser against a
// build (shots.mjs, handout.mjs, the bench through bench/server.mjs): started, waited for, and
// stopped again — when asked, or when the script exits.
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const VITE = fileURLToPath(new URL('../node_modules/vite/bin/vite.js', import.meta.url));

/**
 * Serves outDir on 127.0.0.1:port and resolves with its base URL and a stop function once it
 * answers. Options: `cwd` to start it in, `config` (a vite config file), `nodeArgs` for Node.
 */
export async function startPreview(outDir, port, { cwd, config, nodeArgs = [] } = {}) {
  // A server left running on the port would answer before this one has failed to bind it
  // (--strictPort), and the script would take pictures or figures of an old build.
  if (await answers(`http://127.0.0.1:${port}/`))
    throw new Error(`port ${port} is taken: another server answers there (an old preview?)`);
  const args = [...nodeArgs, VITE, 'preview', '--outDir', outDir, '--port', String(port)];
  args.push('--strictPort', ...(config ? ['--config', config] : []));
  args.push('--host', '127.0.0.1', '--bypass-lock', '--logLevel', 'warn');
  const child = spawn(process.execPath, args, { cwd, stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => (stderr += d));
  const base = `http://127.0.0.1:${port}/`;
  const stop = () => {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGTERM');
  };
  process.once('exit', stop);
  for (let i = 0; i < 150; i++) {
    if (child.exitCode !== null) break;
    try {
      if ((await fetch(base)).ok) return { base, stop };
    } catch {
      // Not listening yet.
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  stop();
  throw new Error(`vite preview did not start on port ${port}: ${stderr.trim() || 'no answer'}`);
}

/** Whether anything answers HTTP at `url` now. */
async function answers(url) {
  try {
    await fetch(url);
    return true;
  } catch {
    return false;
  }
}
