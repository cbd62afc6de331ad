// @vitest-environment happy-dom
/** The chapter contract's DOM part (contract.ts) for the chapters at odd places in the registry. */
import { describeContract } from './contract';

describeContract(1);
