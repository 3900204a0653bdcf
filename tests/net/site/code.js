function initialize() { ready = 0.25; }
