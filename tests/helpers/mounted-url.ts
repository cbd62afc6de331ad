/**
 * The URL of a chapter mounted in a DOM test, as the shell would have written it by now: from the last state the
 * chapter reported, or, before any change, from the query it was opened with (the shell rewrites that on opening).
 */
import { parseParams } from '../../src/app/params';
import { chapterParams } from '../../src/app/runtime';
import { loadChapter } from '../code/chapter';
import { urlParams } from './chapter-url';

export async function mountedUrl(
  chapterId: string,
  opened: string,
  changes: readonly Readonly<Record<string, unknown>>[],
): Promise<URLSearchParams> {
  const initial = () => parseParams(chapterParams(chapter), new URLSearchParams(opened)).state;
  const chapter = await loadChapter(chapterId);
  return urlParams(chapterId, changes.at(-1) ?? initial());
}
