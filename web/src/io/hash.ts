// The current configuration lives in the URL hash as the user edits (a reload or a crash
// restores it; SPEC "Share"). An edit pushes a history entry, so back/forward walk
// through configurations; scrubbing the steps only replaces the current entry.

import type { Store } from "../state/store";
import { cloneConfig } from "../state/config";
import { decodeShareHash, encodeShareHash, isShareHash, ShareLinkError } from "./share";
import type { CornerConfig } from "../state/types";

export interface HashSyncOptions {
  /** A link could not be opened: say so, then the caller falls back. `initial`: the page
   *  opened on it (nothing else to show); otherwise the current corner is kept. */
  onBadLink(error: ShareLinkError, initial: boolean): void;
  /** A link (or back/forward) brought a configuration. */
  onLinkConfig(config: CornerConfig): void;
  /** Back to the page without a hash: the default corner. */
  defaultConfig: CornerConfig;
  /** While true the hash belongs to someone else (the detail editor): nothing is written. */
  paused?(): boolean;
}

export class HashSync {
  /** The hash we wrote last: a `hashchange` to it is our own doing. */
  private written = "";
  private seq = 0;
  private stepTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private store: Store,
    private opts: HashSyncOptions,
  ) {
    store.signals.configChanged.add((reason) => {
      if (reason === "history" || reason === "link") return void this.write("replace");
      void this.write("push");
    });
    store.signals.stepChanged.add(() => {
      if (this.stepTimer) clearTimeout(this.stepTimer);
      this.stepTimer = setTimeout(() => void this.write("replace"), 200);
    });
    // Traversal fires popstate, a typed or pasted hash fires hashchange: handle both once.
    window.addEventListener("hashchange", () => void this.onHashChange());
    window.addEventListener("popstate", () => void this.onHashChange());
  }

  /** The configuration of the current URL, if it carries one (errors go to `onBadLink`). */
  async readInitial(): Promise<CornerConfig | null> {
    const hash = location.hash;
    if (!isShareHash(hash)) return null;
    try {
      return await decodeShareHash(hash);
    } catch (e) {
      if (e instanceof ShareLinkError) this.opts.onBadLink(e, true);
      else this.opts.onBadLink(new ShareLinkError("damaged", String(e)), true);
      return null;
    }
  }

  /** The link for the current configuration and step. */
  async link(): Promise<string> {
    const c = cloneConfig(this.store.config);
    c.step = this.store.step;
    const hash = await encodeShareHash(c);
    return location.href.split("#")[0] + hash;
  }

  private async write(mode: "push" | "replace"): Promise<void> {
    const id = ++this.seq;
    const c = cloneConfig(this.store.config);
    c.step = this.store.step;
    const hash = await encodeShareHash(c);
    if (id !== this.seq || hash === location.hash || this.opts.paused?.()) return;
    this.written = hash;
    const url = location.pathname + location.search + hash;
    if (mode === "push") history.pushState(null, "", url);
    else history.replaceState(null, "", url);
  }

  private async onHashChange(): Promise<void> {
    const hash = location.hash;
    if (hash === this.written) return;
    this.written = hash;
    if (hash === "") return this.opts.onLinkConfig(cloneConfig(this.opts.defaultConfig));
    if (!isShareHash(hash)) return;
    try {
      this.opts.onLinkConfig(await decodeShareHash(hash));
    } catch (e) {
      this.opts.onBadLink(e instanceof ShareLinkError ? e : new ShareLinkError("damaged", String(e)), false);
    }
  }
}
