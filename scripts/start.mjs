// `npm start`: set up what is missing, build the wasm core, serve the app with vite
// (http://127.0.0.1:5173 unless --port says otherwise). Extra arguments go to vite.
import { spawn } from 'node:child_process';
import { buildWasm } from './build-wasm.mjs';
import { ROOT, bin, log } from './lib.mjs';
import { setup } from './setup.mjs';

try {
  setup();
  buildWasm();
} catch (e) {
  console.error(`[cornerfold] ${e.message}`);
  process.exit(1);
}

const extra = process.argv.slice(2);
const args = ['--config', 'web/vite.config.ts', ...(extra.includes('--host') ? [] : ['--host', '127.0.0.1']), ...extra];
log(`$ vite ${args.join(' ')}`);
const vite = spawn(bin('vite'), args, { cwd: ROOT, stdio: 'inherit' });
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => vite.kill(signal));
vite.on('close', (code, signal) => process.exit(code ?? (signal ? 0 : 1)));
