// An error the studio answers with its own status code and one-line message.
export class HttpError extends Error {
  /**
   * @param {number} status
   * @param {string} message
   */
  constructor(status, message) { super(message); this.status = status; }
}
