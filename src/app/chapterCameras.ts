/**
 * A mounted chapter's 3D cameras as the URL's `cam=` speaks of them: placed as the link gave them (an entry that
 * names no view or holds no numbers is a notice), told back to the shell when the student moves one, and written
 * back as `cam=` with the views still at their own start left out.
 */
import type { Translate } from '../i18n';
import { camerasIn, type CameraHandle, type CameraPosition } from '../scene/cameraHub';
import { formatCameras, parseCameras } from './cameras';
import type { Notice } from './params';

export interface ChapterCameras {
  /** The positions the link gave, by view (R goes back to them). */
  readonly opened: ReadonlyMap<string, CameraPosition>;
  /** Puts each view's camera where `positions` says, and every other one at its own start. */
  set(positions: ReadonlyMap<string, CameraPosition>): void;
  /** `cam=` for the cameras now, or null when every one is at its own start. */
  param(): string | null;
  /** The positions of the cameras the student moved from their view's start, by view. */
  moved(): ReadonlyMap<string, CameraPosition>;
  /** Puts the cameras of the views `positions` names there, and leaves the others. */
  place(positions: ReadonlyMap<string, CameraPosition>): void;
  /** Finds the views again, after a scene was made again in its place (presenter mode). */
  rescan(): void;
  dispose(): void;
}

/** The cameras of the views under `root`, from the URL's `cam=` (`raw`). */
export function chapterCameras(
  root: HTMLElement,
  raw: string | null,
  t: Translate<string>,
  events: { readonly onNotices: (notices: readonly Notice[]) => void; readonly onCamera: () => void },
): ChapterCameras {
  let views: (readonly [CameraHandle, string])[] = [];
  let stops: (() => void)[] = [];
  const scan = () => {
    for (const stop of stops) stop();
    const handles = camerasIn(root);
    views = handles.flatMap((handle) => handle.views.map((view) => [handle, view] as const));
    stops = handles.map((handle) => handle.onChange(() => events.onCamera()));
  };
  scan();
  const parsed = parseCameras(
    raw,
    views.map(([, view]) => view),
  );
  const set = (positions: ReadonlyMap<string, CameraPosition>) => {
    for (const [handle, view] of views) handle.setPosition(view, positions.get(view) ?? null);
  };
  if (parsed.positions.size > 0) set(parsed.positions);
  if (parsed.rejected.length > 0)
    events.onNotices(
      parsed.rejected.map((value) => ({ kind: 'invalid', name: 'cam', value, used: t('camera.default') })),
    );
  const moved = () =>
    new Map(
      views
        .filter(([handle, view]) => !handle.isDefault(view))
        .map(([handle, view]) => [view, handle.position(view)] as const),
    );
  return {
    opened: parsed.positions,
    set,
    param: () => formatCameras([...moved()]),
    moved,
    place(positions) {
      for (const [handle, view] of views) {
        const position = positions.get(view);
        if (position) handle.setPosition(view, position);
      }
    },
    rescan: scan,
    dispose: () => stops.forEach((stop) => stop()),
  };
}
