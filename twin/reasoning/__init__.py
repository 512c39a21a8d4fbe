"""Language reasoning: instruction parsing, experience memory, placement planners, and the
paper's three prompts (``prompts``) the LLM planners send through ``twin.llm``."""
