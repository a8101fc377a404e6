// TEMPORARY: replaced by the app helper.
int main() { return 0; }
