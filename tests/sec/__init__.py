"""secrun.sec: chains as values, similarity, the encoder, observed chains, parsing, the library memory."""
