/**
 * Copying to the clipboard, for the share tools and the code lens. The
 * clipboard is refused on an http page and in a frame not allowed
 * `clipboard-write`; the caller then shows the text selected, to copy by hand.
 */

/** Writes `text` to the clipboard; resolves true when it was written, false when refused (never rejects). */
export async function copyText(text: string): Promise<boolean> {
  try {
    // `navigator.clipboard` is missing on an insecure page: the TypeError counts as a refusal too.
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
