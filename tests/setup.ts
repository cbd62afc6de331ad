/**
 * Property tests run with a fixed seed, so a failure is reproducible: fast-check
 * prints the seed and the path of the counterexample in its message. Set
 * FC_SEED to explore other inputs.
 */
import fc from 'fast-check';
import { loadShellTexts } from '../src/i18n';

const seed = Number(process.env.FC_SEED ?? 20261215);
fc.configureGlobal({ seed });

// The shell's Korean is fetched by the app before it shows Korean; the tests translate at once.
await loadShellTexts('ko');
