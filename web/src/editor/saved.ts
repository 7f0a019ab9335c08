// "My details": the designer's own details kept in the browser (IndexedDB), one record per
// name holding the `cornerfold-detail/1` text the core wrote. A save is one IndexedDB
// transaction and the text is checked by the core before it starts, so a failed save
// (invalid detail, quota, a closed database) leaves the previous version as it was.

export interface SavedDetail {
  name: string;
  /** The `cornerfold-detail/1` document as text. */
  text: string;
  /** Milliseconds since the epoch. */
  saved: number;
}

const DB_NAME = "cornerfold";
const STORE = "my-details";

function open(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    if (typeof indexedDB === "undefined")
      return reject(new Error("this browser keeps no data for pages (IndexedDB is not available)"));
    const req = indexedDB.open(DB_NAME, 1);
    req.onupgradeneeded = () => {
      if (!req.result.objectStoreNames.contains(STORE)) req.result.createObjectStore(STORE, { keyPath: "name" });
    };
    req.onsuccess = () => resolve(req.result);
    req.onerror = () => reject(req.error ?? new Error("could not open the browser's storage"));
    req.onblocked = () => reject(new Error("the browser's storage is blocked by another tab of this page"));
  });
}

function run<T>(mode: IDBTransactionMode, f: (s: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  return open().then(
    (db) =>
      new Promise<T>((resolve, reject) => {
        let result: T;
        const tx = db.transaction(STORE, mode);
        const req = f(tx.objectStore(STORE));
        req.onsuccess = () => (result = req.result);
        // Resolved only once the transaction has committed: then the data is on disk.
        tx.oncomplete = () => {
          db.close();
          resolve(result);
        };
        tx.onabort = tx.onerror = () => {
          db.close();
          reject(tx.error ?? req.error ?? new Error("the browser's storage refused the change"));
        };
      }),
  );
}

export function listSaved(): Promise<SavedDetail[]> {
  return run("readonly", (s) => s.getAll() as IDBRequest<SavedDetail[]>).then((all) =>
    all.sort((a, b) => a.name.localeCompare(b.name)),
  );
}

export function getSaved(name: string): Promise<SavedDetail | undefined> {
  return run("readonly", (s) => s.get(name) as IDBRequest<SavedDetail | undefined>);
}

/** Write (or replace) one detail; `check` runs first and a throw stops the save. */
export async function putSaved(record: SavedDetail, check: (text: string) => Promise<void>): Promise<void> {
  await check(record.text);
  await run("readwrite", (s) => s.put(record));
}

export function deleteSaved(name: string): Promise<undefined> {
  return run("readwrite", (s) => s.delete(name) as IDBRequest<undefined>);
}
