// What a file's format version says about how its run was scored. From the
// versions below on, a config's "locomotion" is the profile that measures
// the feet (lib/fitness/locomotion.js: h the leg length, an effort term);
// a file written before them recorded the profile as it then was, which is
// kept as "locomotion-v1" (lib/fitness/locomotion-v1.js), so that every
// elite, checkpoint and run config written before replays and resumes to
// the bit. Only files skelevo writes carry a version; a settings file a user
// writes means today's profiles.

/** The first version of each file kind whose "locomotion" is today's. */
export const FEET_FORMAT = Object.freeze({ elite: 4, checkpoint: 4, config: 3 });

/**
 * The config a file of this kind and version recorded, in today's names.
 * @template {Record<string, unknown> | undefined} C
 * @param {C} config  as the file holds it (not changed)
 * @param {keyof typeof FEET_FORMAT} kind
 * @param {unknown} version  the file's format version
 * @returns {C}
 */
export function recordedConfig(config, kind, version) {
  // Tied to the names by nature: files from before FEET_FORMAT said "locomotion" and meant the
  // profile now named locomotion-v1, so this one migration reads a profile's name, and no property could stand in.
  if (config && typeof config === 'object' && config.fitness === 'locomotion' && typeof version === 'number' && version < FEET_FORMAT[kind]) {
    return /** @type {C} */ ({ ...config, fitness: 'locomotion-v1' });
  }
  return config;
}
