"""Semantic analysis: the types (`types`), the symbol table built from the declarations
(`index`, with `namespaces` for global variable lists and `constants` for constant
folding), the standard library's signatures (`stdlib`), and the checker that validates
the bodies and hands the compiler a `CheckedProgram` (`checker`)."""
