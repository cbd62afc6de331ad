/** Some of a viewport's views orbiting together (euler's two teapots compared side by side). */
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { View, Viewport } from './viewport';

/** Orbits moving together (linkOrbits): switch the link on and off, and undo it. */
export interface OrbitLink {
  /** On: orbiting any of the views turns the others alike; switching it on brings them to the first view's camera. */
  setLinked(linked: boolean): void;
  dispose(): void;
}

/**
 * Links the orbits of some of a viewport's views, e.g. two teapots compared
 * side by side: orbiting (or zooming) one gives the others the same camera
 * direction, distance and up about their own targets, so that the comparison
 * stays a comparison from any side. Views without orbit controls are left
 * out. The link starts as `linked` says.
 */
export function linkOrbits(viewport: Viewport, ids: readonly string[], linked = true): OrbitLink {
  const views = ids
    .map((id) => viewport.view(id))
    .filter((view): view is View & { controls: OrbitControls } => view.controls !== null);
  let on = linked;
  let following = false;
  const follow = (leader: View & { controls: OrbitControls }) => {
    // Each follower's own update reports a change too: only the view the student moved leads.
    if (!on || following) return;
    following = true;
    const offset = leader.camera.position.clone().sub(leader.controls.target);
    for (const view of views) {
      if (view === leader) continue;
      view.camera.up.copy(leader.camera.up);
      view.camera.position.copy(view.controls.target).add(offset);
      view.controls.update();
    }
    following = false;
    viewport.requestRender();
  };
  const listeners = views.map((view) => {
    const listener = () => follow(view);
    view.controls.addEventListener('change', listener);
    return () => view.controls.removeEventListener('change', listener);
  });
  if (on && views[0]) follow(views[0]);
  return {
    setLinked(value) {
      if (value === on) return;
      on = value;
      if (on && views[0]) follow(views[0]);
    },
    dispose() {
      for (const remove of listeners) remove();
    },
  };
}
