"""The front end: ST text (plain `.st` files, TwinCAT XML objects, conditional compilation
resolved first) lexed and parsed into the frozen AST of `ast`, with every malformed input a
located E00x diagnostic. `parser` is the entry point; `printer` turns a tree back into ST."""
