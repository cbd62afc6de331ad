/**
 * Offline after the first visit: registers the service worker that vite-plugin-pwa builds. When a new
 * deploy is found, the page offers a Reload (the old worker still serves this load); an embedded
 * frame never reloads itself and shows nothing (a slide is not the place to ask).
 */
import { registerSW } from 'virtual:pwa-register';
import { translator } from '../i18n';
import { el } from '../ui/dom';

export function registerOffline(): void {
  if (!('serviceWorker' in navigator)) return;
  const updateNow = registerSW({
    onNeedRefresh() {
      if (document.documentElement.classList.contains('embed')) return;
      const t = translator(document.documentElement.lang === 'ko' ? 'ko' : 'en');
      const reload = el('button', { type: 'button', className: 'button primary', text: t('update.reload') });
      const later = el('button', { type: 'button', className: 'button', text: t('update.later') });
      const notice = el(
        'div',
        { className: 'update-notice', role: 'status' },
        el('span', { text: t('update.ready') }),
        reload,
        later,
      );
      reload.addEventListener('click', () => void updateNow(true));
      later.addEventListener('click', () => notice.remove());
      document.body.append(notice);
    },
  });
}
