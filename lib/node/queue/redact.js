// Redis URLs as we print them: the password never appears. Apart from the
// connection code so that printing a URL does not load ioredis.

/**
 * The URL with any password replaced by ***, for messages and logs.
 * @param {string} url
 * @returns {string}
 */
export function redactUrl(url) {
  try {
    const u = new URL(url);
    if (u.password) u.password = '***';
    return u.toString();
  } catch {
    return '(an invalid URL)';
  }
}
