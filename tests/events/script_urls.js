// Script C's code, read from a file by relative URL (script_urls.wrl).
function initialize() { n = 3; }
