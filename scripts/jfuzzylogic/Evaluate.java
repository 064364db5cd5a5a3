// bbfm's driver of jFuzzyLogic (not part of jFuzzyLogic): evaluates one FCL
// file's function block on rows of inputs, in order, and prints a table in
// fuzzylite's .fld layout: a header of the input then output names, then one
// row per input row, every number as Java's shortest round-trip decimal.
//
//   java -cp CLASSES:. Evaluate FILE.fcl BLOCK INPUT_NAMES OUTPUT_NAMES < rows
//
// INPUT_NAMES and OUTPUT_NAMES are comma-separated; each line of standard
// input holds one value per input. jFuzzyLogic keeps each output's last
// value when nothing fires and the block has no DEFAULT: rows are evaluated
// in the order given, as bbfm's test evaluates them.

import java.io.BufferedReader;
import java.io.InputStreamReader;

import net.sourceforge.jFuzzyLogic.FIS;
import net.sourceforge.jFuzzyLogic.FunctionBlock;

public class Evaluate {
	public static void main(String[] args) throws Exception {
		if (args.length != 4) {
			System.err.println("usage: Evaluate FILE.fcl BLOCK INPUTS OUTPUTS < rows");
			System.exit(2);
		}
		FIS fis = FIS.load(args[0], false);
		if (fis == null) {
			System.err.println("jFuzzyLogic cannot read " + args[0]);
			System.exit(1);
		}
		FunctionBlock block = fis.getFunctionBlock(args[1]);
		if (block == null) {
			System.err.println("no function block " + args[1] + " in " + args[0]);
			System.exit(1);
		}
		String[] inputs = args[2].split(",");
		String[] outputs = args[3].split(",");
		StringBuilder header = new StringBuilder();
		for (String name : inputs) header.append(name).append(' ');
		for (String name : outputs) header.append(name).append(' ');
		System.out.println(header.toString().trim());
		BufferedReader reader = new BufferedReader(new InputStreamReader(System.in));
		String line;
		while ((line = reader.readLine()) != null) {
			line = line.trim();
			if (line.isEmpty()) continue;
			String[] values = line.split("\\s+");
			StringBuilder row = new StringBuilder();
			for (int i = 0; i < inputs.length; i++) {
				double value = Double.parseDouble(values[i]);
				block.setVariable(inputs[i], value);
				row.append(Double.toString(value)).append(' ');
			}
			block.evaluate();
			for (String name : outputs) {
				row.append(Double.toString(block.getVariable(name).getValue())).append(' ');
			}
			System.out.println(row.toString().trim());
		}
	}
}
