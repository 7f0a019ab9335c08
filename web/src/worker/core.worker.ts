// The Web Worker that owns the WASM core. It loads the core, says `ready`, and answers
// requests in order. After a panic the module's state is unknown: the worker reports
// `crashed` and closes; the page's client starts a fresh one.

import { loadCore } from '../core/load.js';
import { CoreError, toCoreError } from '../core/errors.js';
import { handle, transferables } from './handler.js';
import type { FromWorker, Request } from './protocol.js';

const send = (message: FromWorker, transfer: Transferable[] = []) => self.postMessage(message, { transfer });

const core = loadCore();

core.then(
  (c) => send({ type: 'ready', version: c.version() }),
  (e: unknown) => {
    send({ type: 'crashed', error: toCoreError(e, () => undefined).toData() });
    self.close();
  },
);

self.addEventListener('message', (event: MessageEvent<Request>) => {
  const request = event.data;
  core.then(
    (c) => {
      const reply = handle(c, request);
      send(reply, transferables(reply));
      if (!reply.ok && reply.error.kind === 'panic') {
        send({ type: 'crashed', error: reply.error });
        self.close();
      }
    },
    () => {
      const error = new CoreError('crashed', 'the WASM core did not load');
      send({ id: request.id, type: request.type, ok: false, error: error.toData() });
    },
  );
});
