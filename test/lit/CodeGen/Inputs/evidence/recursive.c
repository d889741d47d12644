/* A hand-made recursive pair: the evidence's call-graph check must fail. */
int ping(int n);
int pong(int n) { return n > 0 ? ping(n - 1) : 0; }
int ping(int n) { return n > 0 ? pong(n - 1) + 1 : 0; }
