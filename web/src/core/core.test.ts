// The real WASM core, loaded in Node: what the bindings promise the UI.
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Core } from './core.js';
import { CoreError, parseErrorMessage } from './errors.js';
import { loadCoreNode } from './load-node.js';

const CUBE = {
  format: 'cornerfold-corner/1',
  skeleton: { top: [0, 0, 0], edges: [[-1, 0, 0], [0, -1, 0], [0, 0, -1]] },
  details: ['library:parapet'],
  assign: [0, 0, 0],
};

/** The error a call throws (fails the test when it does not throw). */
function thrown(call: () => unknown): CoreError {
  try {
    call();
  } catch (e) {
    if (e instanceof CoreError) return e;
    throw new Error(`expected a CoreError, got ${String(e)}`);
  }
  throw new Error('expected the call to throw');
}

let core: Core;
beforeAll(async () => {
  core = await loadCoreNode();
});

describe('the core in Node', () => {
  it('reports the workspace version', () => {
    const toml = readFileSync(new URL('../../../Cargo.toml', import.meta.url), 'utf8');
    const version = /\[workspace\.package\][^[]*?\nversion\s*=\s*"([^"]+)"/.exec(toml)?.[1];
    expect(version).toBeDefined();
    expect(core.version()).toBe(version);
  });

  it('normalises a configuration, filling in the documented defaults', () => {
    const config = core.parseCornerConfig(JSON.stringify(CUBE), 'cube.json');
    // docs/formats.md: T = 0.01 m, α = 20°, score field x+y², cap "extend".
    expect(config.params).toEqual({ T: 0.01, alpha_deg: 20, score_field: 'x+y2', cap: 'extend' });
    expect(config.assign).toEqual([0, 0, 0]);
  });

  it('names file, line and column of malformed JSON, as bad input', () => {
    const e = thrown(() => core.parseCornerConfig('{\n  "format": "cornerfold-corner/1",\n  oops\n}', 'broken.json'));
    expect(e.kind).toBe('bad_input');
    expect(e.message).toMatch(/^broken\.json: line 3, column 3: /);
  });

  it('rejects a foreign format version before composing or solving', () => {
    const foreign = JSON.stringify({ ...CUBE, format: 'cornerfold-corner/9' });
    for (const call of [() => core.composeCorner(foreign, 'f.json'), () => core.solveCorner(foreign, 'f.json')]) {
      const e = thrown(call);
      expect(e.kind).toBe('bad_input');
      expect(e.message).toContain('f.json: format: expected "cornerfold-corner/1"');
    }
  });

  it('gives a detail file error the file name', () => {
    const e = thrown(() => core.parseDetail('[1, 2', 'eave.detail.json'));
    expect(e.kind).toBe('bad_input');
    expect(e.message).toMatch(/^eave\.detail\.json: line 1, column 5: /);
  });

  it('answers compose and solve of a valid configuration with a result or a typed error', () => {
    // Until every stage lands these are typed errors; once they land, real results.
    const text = JSON.stringify(CUBE);
    for (const call of [() => core.composeCorner(text, 'cube.json'), () => core.solveCorner(text, 'cube.json')]) {
      try {
        const result = call();
        expect(result).toBeTypeOf('object');
      } catch (e) {
        expect(e).toBeInstanceOf(CoreError);
        expect(['bad_input', 'unsolvable', 'not_implemented']).toContain((e as CoreError).kind);
      }
    }
  });
});

describe('error messages', () => {
  it('split the kind prefix of the bindings', () => {
    expect(parseErrorMessage('unsolvable: face 2: rule ILP: no room')).toEqual({ kind: 'unsolvable', message: 'face 2: rule ILP: no room' });
    expect(parseErrorMessage('not_implemented: x\ny')).toEqual({ kind: 'not_implemented', message: 'x\ny' });
    // A message without a known prefix is a bug of ours, not the user's.
    expect(parseErrorMessage('bad: thing')).toEqual({ kind: 'internal', message: 'bad: thing' });
  });
});
