// Drag-and-drop onto the page and a file picker for keyboard users.

export function installDrop(target: HTMLElement, onFiles: (files: File[]) => void): void {
  let depth = 0;
  target.addEventListener("dragenter", (e) => {
    e.preventDefault();
    depth++;
    target.classList.add("dropping");
  });
  target.addEventListener("dragover", (e) => {
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = "copy";
  });
  target.addEventListener("dragleave", () => {
    if (--depth <= 0) {
      depth = 0;
      target.classList.remove("dropping");
    }
  });
  target.addEventListener("drop", (e) => {
    e.preventDefault();
    depth = 0;
    target.classList.remove("dropping");
    const files = [...(e.dataTransfer?.files ?? [])];
    if (files.length) onFiles(files);
  });
}

export function filePicker(onFiles: (files: File[]) => void): HTMLInputElement {
  const input = document.createElement("input");
  input.type = "file";
  input.multiple = true;
  input.id = "file-input";
  input.accept = ".obj,.json,.dxf";
  input.addEventListener("change", () => {
    const files = [...(input.files ?? [])];
    input.value = "";
    if (files.length) onFiles(files);
  });
  return input;
}
