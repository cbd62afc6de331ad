import './app/styles.css';
import { startShell } from './app/shell';
import { registerOffline } from './app/offline';

const root = document.getElementById('app');
if (root) startShell(root);
// Only the built site has a service worker (the dev server would serve stale modules from it).
if (import.meta.env.PROD) registerOffline();
